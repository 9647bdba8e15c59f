% Unit tests of matching.pl: default policies, paths, frame matching.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(matching).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(scenario).
:- use_module(events).
:- use_module(matching).
:- use_module(episodic, [memory_train/2, memory_type/3]).
:- use_module(recall, [memory_recall/2, recall_parts/6]).
:- use_module(journal, [journal_watch_generation/2]).

background_clauses([
    scenario(matching_units, "background of the matching unit tests"),
    region(kitchen), region(hallway),
    object(apple_1, apple), object(banana_1, banana), object(some_fruit, fruit),
    object(glass_1, glass), object(table, table), object(floor, floor),
    object(jack, friend),
    subclass(apple, fruit), subclass(banana, fruit), subclass(friend, person),
    critical_class(hazard, 1, none),
    critical_class(trip_hazard, 1, hazard),
    critical_class(hospitality, 2, none),
    critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]),
    critical_state(trip_hazard, on(F, floor), [isa(F, fruit)]),
    critical_state(hospitality, at_house(P), [isa(P, friend), \+ holding(P, _)])
]).

fresh :-
    kb_open_memory([]),
    read_background(S),
    memory_background(S).

read_background(S) :-
    tmp_file_stream(text, File, Out),
    call_cleanup(( call_cleanup(write_background(Out), close(Out)),
                   scenario_read(File, S) ),
                 delete_file(File)).

write_background(Out) :-
    background_clauses(Cs),
    forall(member(C, Cs), portray_clause(Out, C)).

obs(Iso, Region, Atoms, Result) :-
    time_stamp(Iso, Secs),
    memory_observe(Iso, Secs, Region, Atoms, Result).

ev(Iso, Region, Atoms, E) :-
    obs(Iso, Region, Atoms, R),
    (   R = event(E, _, _)
    ->  true
    ;   throw(error(no_event(Iso, Atoms, R), _))
    ).

% glass_1 falls off the table and breaks: effects broken(glass_1),
% not(on(glass_1, table)), on(glass_1, floor)
glass_breaks(E) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E).

% fruit_falls: an apple falls, then a banana; the type is generalised to
% fruit (its effect's argument has the class fruit and no name)
fruit_falls(G) :-
    ev('2026-03-02T08:40:00', kitchen, [on(apple_1, floor)], E1),
    memory_train(E1, fruit_falls),
    ev('2026-03-02T08:50:00', kitchen, [not(on(apple_1, floor))], _),
    ev('2026-03-03T08:40:00', kitchen, [on(banana_1, floor)], E2),
    memory_train(E2, fruit_falls),
    ev('2026-03-03T08:50:00', kitchen, [not(on(banana_1, floor))], _),
    memory_type(fruit_falls, G, 2).

% a predicate frame of a literal over the object frames of the background
pred(Lit, F) :-
    (   Lit = not(P) -> Neg = true ; P = Lit, Neg = false ),
    P =.. [N|Args],
    length(Args, Ar),
    maplist(object_frame, Args, Objs),
    frame_new(predicate, F, [name=N, arity=Ar, arguments=Objs, negated=Neg]).

default_policy(event, [match(action)]).
default_policy(action, [match(preconditions), match(effects)]).
default_policy(predicate, [match(name), match(arity), match(arguments), match(negated)]).
default_policy(object, [match(class)]).
default_policy(location, [match(room_name)]).
default_policy(temporal_relation, [match(relation)]).
default_policy(connected_event, [match(event), match(temporal_relation)]).

		 /*******************************
		 *       DEFAULT POLICIES       *
		 *******************************/

test(default_policies_match_on_their_slots, [setup(fresh), cleanup(kb_close)]) :-
    forall(default_policy(F, Conds),
           ( msort(Conds, Sorted),
             rdr_root(F, Root),
             rdr_rule(F, Root, none, [], no_match),
             findall(Id-C-K, rdr_rule(F, Id, Root, C, K), [_-Sorted-match]) )).

test(time_has_only_its_default_rule, [setup(fresh), cleanup(kb_close)]) :-
    findall(Id-C-K, rdr_rule(time, Id, _, C, K), [1-[]-no_match]).

test(time_never_matches_by_default, [setup(fresh), cleanup(kb_close), K == no_match]) :-
    frames_match(time_2026_3_2_8_40, time_2026_3_2_8_40, K, _).

test(default_policies_are_made_once, [setup(fresh), cleanup(kb_close)]) :-
    aggregate_all(count, rdr_rule(_, _, _, _, _), N),
    matching_init,
    aggregate_all(count, rdr_rule(_, _, _, _, _), N).

test(frame_without_a_policy_uses_its_ancestors, [setup(fresh), cleanup(kb_close)]) :-
    frame_define(visit, [event], []),
    frame_define(morning_visit, [visit], []),
    policy_of(morning_visit, event),
    own_policy(visit),
    policy_of(visit, visit),
    policy_of(morning_visit, visit),
    findall(C-K, rdr_rule(visit, _, _, C, K), VisitRules),
    findall(C-K, rdr_rule(event, _, _, C, K), EventRules),
    VisitRules == EventRules.

test(frame_with_no_policy_anywhere, [setup(fresh), cleanup(kb_close),
                                     throws(error(existence_error(policy, lonely), _))]) :-
    frame_define(lonely, [], []),
    policy_of(lonely, _).

test(event_matches_by_action_by_default, [setup(fresh), cleanup(kb_close)]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    ev('2026-03-02T08:20:00', kitchen, [not(on(glass_1, floor))], _),
    obs('2026-03-03T18:00:00', hallway, [on(glass_1, table)], none),
    ev('2026-03-03T18:10:00', hallway, [on(glass_1, floor)], E2),
    ev('2026-03-03T19:00:00', hallway, [at_house(jack)], E3),
    policy_of(E1, event),
    frames_match(E1, E2, match, Path),
    Path == [1, 2],
    frames_match(E1, E3, no_match, [1]).

		 /*******************************
		 *            PATHS             *
		 *******************************/

test(path_values_of_plain_paths, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E),
    path_values(E, end_time/weekday, [monday]),
    path_values(E, end_time/hour, [8]),
    path_values(E, end_location/room_name, [kitchen]),
    path_values(E, end_location/nothing_here, []),
    path_values(E, no_such_slot/room_name, []).

test(path_values_through_a_predicate_selector, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E),
    path_values(E, action/effects/on(1)/name, [glass_1]),
    path_values(E, action/effects/on(1)/class, [glass]),
    path_values(E, action/effects/broken(1)/name, [glass_1]),
    % the negated item not(on(glass_1, table)) is not selected by on(2)
    path_values(E, action/effects/on(2)/name, [floor]),
    path_values(E, action/effects/on(3)/name, []),
    path_values(E, action/effects/at_house(1)/name, []).

test(path_values_through_a_negated_selector, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E),
    path_values(E, action/effects/not(on(2))/name, [table]),
    path_values(E, action/preconditions/not(on(1))/name, [glass_1]),
    path_values(E, action/preconditions/not(on(2))/name, [floor]),
    path_values(E, action/preconditions/on(2)/name, [table]),
    path_values(E, action/effects/not(broken(1))/name, []).

test(path_differs_when_the_case_has_none_of_the_values, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E1),
    ev('2026-03-03T18:00:00', hallway, [at_house(jack)], E2),
    path_differs(E1, E2, end_location/room_name),
    path_differs(E1, E2, end_time/weekday),
    \+ path_differs(E1, E1, end_location/room_name),
    \+ path_differs(E1, E1, action/effects/on(1)/name).

test(path_differs_on_a_class_leaf_follows_isa, [setup(fresh), cleanup(kb_close)]) :-
    fruit_falls(G),
    path_values(G, action/effects/on(1)/class, [fruit]),
    ev('2026-03-04T08:40:00', kitchen, [on(apple_1, floor)], Apple),
    ev('2026-03-04T09:00:00', kitchen, [on(glass_1, floor), broken(glass_1)], Glass),
    \+ path_differs(G, Apple, action/effects/on(1)/class),
    path_differs(G, Glass, action/effects/on(1)/class).

test(path_differs_needs_a_value_in_the_type, [setup(fresh), cleanup(kb_close)]) :-
    fruit_falls(G),
    path_values(G, action/effects/on(1)/name, []),
    ev('2026-03-04T08:40:00', kitchen, [on(apple_1, floor)], Apple),
    \+ path_differs(G, Apple, action/effects/on(1)/name).

test(leaf_paths_through_predicate_items, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E),
    leaf_paths(E, [], PVs),
    memberchk(action/effects/on(1)/name-glass_1, PVs),
    memberchk(action/effects/not(on(2))/name-table, PVs),
    memberchk(action/preconditions/not(on(1))/class-glass, PVs),
    memberchk(end_time/weekday-monday, PVs),
    memberchk(end_location/room_name-kitchen, PVs).

test(leaf_paths_exclude_slots_at_any_depth, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E),
    leaf_paths(E, [name, end_time], PVs),
    PVs \== [],
    forall(member(P-_, PVs), \+ path_has_slot(P, name)),
    forall(member(P-_, PVs), \+ path_has_slot(P, end_time)),
    % only the slots named are left out
    memberchk(action/effects/on(1)/class-glass, PVs),
    memberchk(start_time/hour-8, PVs).

path_has_slot(S, S) :- !.
path_has_slot(A/B, S) :- ( B == S -> true ; path_has_slot(A, S) ).

		 /*******************************
		 *           MATCHING           *
		 *******************************/

% The nested time frame of the type has a policy of its own (the weekday
% matters); time frames never match by their default policy, so a match
% shows that the nested frame's own policy was used.
test(frames_match_uses_the_policies_of_nested_frames, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(event, e1, [end_time=new(time, [weekday=monday, hour=8])]),
    frame_subclass(e1, monday_thing, G),
    frame_get(G, end_time, GT),
    own_policy(G),
    rdr_add(G, 1, [match(end_time)], match, e1, _),
    own_policy(GT),
    rdr_add(GT, 1, [match(weekday)], match, e1, _),
    frame_new(event, e2, [end_time=new(time, [weekday=monday, hour=17])]),
    frame_new(event, e3, [end_time=new(time, [weekday=tuesday, hour=8])]),
    frames_match(G, e2, match, _),
    frames_match(G, e3, no_match, _).

test(nested_frame_without_its_own_policy_uses_the_default, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(event, e1, [end_location=new(location, [room_name=hall])]),
    frame_subclass(e1, hall_thing, G),
    own_policy(G),
    rdr_add(G, 1, [match(end_location)], match, e1, _),
    frame_new(event, e2, [end_location=new(location, [room_name=hall])]),
    frame_new(event, e3, [end_location=new(location, [room_name=kitchen])]),
    frames_match(G, e2, match, _),
    frames_match(G, e3, no_match, _).

test(class_matches_its_subclasses, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(object, fruit_object, [class=fruit]),
    frames_match(fruit_object, o_apple_1, match, _),
    frames_match(fruit_object, o_banana_1, match, _),
    frames_match(fruit_object, o_some_fruit, match, _),
    frames_match(fruit_object, o_glass_1, no_match, _).

test(class_does_not_match_its_superclass, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(object, apple_object, [class=apple]),
    frames_match(apple_object, o_some_fruit, no_match, _).

test(arguments_match_element_wise, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(object, fruit_object, [class=fruit]),
    object_frame(floor, Floor),
    frame_new(predicate, fruit_on_floor, [name=on, arity=2, arguments=[fruit_object, Floor],
                                          negated=false]),
    pred(on(apple_1, floor), P1),
    pred(on(apple_1, table), P2),
    pred(on(floor, apple_1), P3),
    pred(not(on(apple_1, floor)), P4),
    frames_match(fruit_on_floor, P1, match, _),
    frames_match(fruit_on_floor, P2, no_match, _),
    frames_match(fruit_on_floor, P3, no_match, _),
    frames_match(fruit_on_floor, P4, no_match, _).

test(multivalued_items_are_alternatives, [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), P1),
    pred(at_house(jack), P2),
    pred(on(glass_1, table), P3),
    frame_new(action, both, [effects=[P1, P2]]),
    frame_new(action, only_jack, [effects=[P2]]),
    frame_new(action, only_glass, [effects=[P3]]),
    % the action policy without preconditions: only the effects
    own_policy(both),
    rdr_add(both, 1, [match(effects)], match, both, _),
    frames_match(both, only_jack, match, _),
    frames_match(both, only_glass, no_match, _).

test(condition_holds_for_each_kind_of_condition, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks(E1),
    ev('2026-03-03T18:00:00', hallway, [at_house(jack)], E2),
    condition_holds(E1, E1, match(end_location)),
    \+ condition_holds(E1, E2, match(end_location)),
    condition_holds(E1, E2, mismatch(end_location)),
    condition_holds(E1, E2, differs(end_location/room_name)),
    \+ condition_holds(E1, E1, differs(end_location/room_name)),
    condition_holds(E1, E2, true).

% The memo of matching.pl follows what would be computed again.

% a value that becomes the name of a frame
test(memo_after_a_value_becomes_a_frame, [setup(kb_open_memory([])), cleanup(kb_close),
                                          [V1, V2, W] == [[jack], [], [tag]]]) :-
    frame_define(box, [], [label, owner]),
    frame_new(box, b1, [owner=jack]),
    path_values(b1, owner, V1),
    path_values(b1, owner/label, _),
    frame_new(box, jack, [label=tag]),
    path_values(b1, owner, V2),
    path_values(b1, owner/label, W).

test(memo_after_a_subclass_takes_a_value_name, [setup(kb_open_memory([])), cleanup(kb_close),
                                                [V1, V2] == [[crate], []]]) :-
    frame_define(box, [], [label, kind]),
    frame_new(box, b1, [kind=crate]),
    frame_new(box, b2, [kind=crate]),
    path_values(b1, kind, V1),
    frame_subclass(b2, crate, _),
    path_values(b1, kind, V2).

% values an if_needed procedure gives are read afresh
:- dynamic mt_weight/1.
mt_weight_of(_, W) :- mt_weight(W).

test(memo_of_if_needed_values, [setup(kb_open_memory([])), cleanup((retractall(mt_weight(_)), kb_close)),
                                [V1, V2] == [[3], [4]]]) :-
    frame_define(parcel, [], [weight-[if_needed(mt_weight_of)]]),
    frame_new(parcel, p1, []),
    retractall(mt_weight(_)), assertz(mt_weight(3)),
    path_values(p1, weight, V1),
    retractall(mt_weight(_)), assertz(mt_weight(4)),
    path_values(p1, weight, V2).

% What a supposed cue's recall matched of stored frames is kept, and is
% what matching them again gives; nothing of the supposed frames is.
supposed_matches(Effs, Ms) :-
    event_suppose(supposed(none, none, Effs), supposed_recall(Ms)).

supposed_recall(Ms, E) :-
    memory_recall(E, R),
    recall_parts(R, _, _, _, Ms, _).

memo_facts(Fs) :-
    findall(memo(G, I, C), matching:memo_(_, _, G, I, C, _), Fs).

test(a_supposition_keeps_its_matches_of_stored_frames, [setup(fresh), cleanup(kb_close)]) :-
    fruit_falls(_),
    matching:memo_clear,
    supposed_matches([on(banana_1, floor)], Ms1),
    memo_facts(Kept),
    Kept \== [],
    forall(member(memo(G, I, _), Kept), ( frame_exists(G), frame_exists(I) )),
    supposed_matches([on(banana_1, floor)], Ms2),
    matching:memo_clear,
    supposed_matches([on(banana_1, floor)], Ms3),
    assertion(Ms1 == Ms2),
    assertion(Ms1 == Ms3),
    assertion(Ms1 = [fruit_falls-_|_]),
    forall(member(memo(G, I, C), Kept), frames_match(G, I, C, _)).

test(nothing_is_kept_from_another_generation, [setup(fresh), cleanup(kb_close), Fs == []]) :-
    fruit_falls(G),
    matching:memo_clear,
    journal_watch_generation(matching_changes, Gen),
    Old is Gen - 1,
    matching_memo_keep(memo(Old, [memo_(1, Old, G, G, match, [])])),
    memo_facts(Fs).

:- end_tests(matching).
