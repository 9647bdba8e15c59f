% Unit tests of induction.pl: intersection, induction, exceptions, rules.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(induction).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(scenario).
:- use_module(events).
:- use_module(matching, [path_values/3, own_policy/1, frames_match/4]).
:- use_module(induction).
:- use_module(episodic, [memory_train/2, memory_type/3]).

background_clauses([
    scenario(induction_units, "background of the induction unit tests"),
    region(kitchen), region(hallway),
    object(apple_1, apple), object(banana_1, banana),
    object(remote_1, remote), object(bookshelf, bookshelf),
    object(floor, floor), object(jack, friend), object(mia, friend),
    subclass(apple, fruit), subclass(banana, fruit), subclass(friend, person),
    subclass(bookshelf, furniture),
    critical_class(hospitality, 1, none),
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

ev(Iso, Region, Atoms, E) :-
    time_stamp(Iso, Secs),
    memory_observe(Iso, Secs, Region, Atoms, R),
    (   R = event(E, _, _)
    ->  true
    ;   throw(error(no_event(Iso, Atoms, R), _))
    ).

% A friend comes at Time and leaves an hour later.
visits(Friend, Date, HH:MM, E) :-
    format(atom(T1), '~wT~w:~w:00', [Date, HH, MM]),
    atom_number(HH, H), H1 is H + 1,
    format(atom(T2), '~wT~|~`0t~d~2+:~w:00', [Date, H1, MM]),
    ev(T1, hallway, [at_house(Friend)], E),
    ev(T2, hallway, [not(at_house(Friend))], _).

% a predicate frame of a literal over the object frames of the background
% (named F when F is given)
pred(Lit, F) :-
    (   Lit = not(P) -> Neg = true ; P = Lit, Neg = false ),
    P =.. [N|Args],
    length(Args, Ar),
    maplist(object_frame, Args, Objs),
    frame_new(predicate, F, [name=N, arity=Ar, arguments=Objs, negated=Neg]).

% jack_visits, made from jack's visit on Monday 2 March at 08:40 and
% generalised with his visit on Monday 9 March at 08:40 (a case equal to
% the first to a policy): its generic frame and the two events
jack_visits(G, E1, E2) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', '08':'40', E2),
    memory_train(E2, jack_visits),
    memory_type(jack_visits, G, 2).

cornerstones(P, Id, Cs) :-
    findall(C, rdr_cornerstone(P, Id, C), Cs0),
    msort(Cs0, Cs).

rule_count(P, N) :-
    aggregate_all(count, rdr_rule(P, _, _, _, _), N).

		 /*******************************
		 *         INTERSECTION         *
		 *******************************/

% The instance's on(remote_1, bookshelf) shares the name with the type's
% on(apple_1, floor), but its arguments have nothing in common;
% on(banana_1, floor) is the item to pair with.  The remote's item comes
% first, both in the list and in the standard order of frame names, so
% that only pairing by arguments picks the banana's.
test(intersection_pairs_predicates_by_their_arguments, [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    PR = p_2_remote_on_bookshelf, pred(on(remote_1, bookshelf), PR),
    PB = p_1_banana_on_floor, pred(on(banana_1, floor), PB),
    frame_new(action, a1, [effects=[PA]]),
    frame_subclass(a1, falls, G),
    frame_new(action, a2, [effects=[PR, PB]]),
    frame_intersection(G, a2),
    frame_values(G, effects, [_]),
    path_values(G, effects/on(2)/name, [floor]),
    path_values(G, effects/on(1)/class, [fruit]).

% Both of the instance's on items can pair with the type's on(apple_1,
% floor); the one whose arguments are most alike (apple_1 itself) is
% paired, so nothing is generalised.  The banana's item comes first in the
% list and in the standard order of frame names.
test(intersection_pairs_with_the_most_alike_item, [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    PB = p_2_banana_on_floor, pred(on(banana_1, floor), PB),
    PA2 = p_1_apple_on_floor, pred(on(apple_1, floor), PA2),
    frame_new(action, a1, [effects=[PA]]),
    frame_subclass(a1, falls, G),
    frame_new(action, a2, [effects=[PB, PA2]]),
    frame_intersection(G, a2),
    frame_values(G, effects, [_]),
    path_values(G, effects/on(1)/name, [apple_1]),
    path_values(G, effects/on(1)/class, [apple]).

% The type's item lost its sign (noise removed `negated` from the first
% observation): it still pairs with the instance's on(banana_1, floor), so
% the apple's name is dropped; were it kept, the type would keep every
% name it had from then on.
test(intersection_pairs_an_item_without_a_sign, [setup(fresh), cleanup(kb_close)]) :-
    object_frame(apple_1, Apple), object_frame(floor, Floor),
    frame_new(predicate, PA, [name=on, arity=2, arguments=[Apple, Floor]]),
    pred(on(banana_1, floor), PB),
    frame_new(action, a1, [effects=[PA]]),
    frame_subclass(a1, falls, G),
    frame_new(action, a2, [effects=[PB]]),
    frame_intersection(G, a2),
    frame_values(G, effects, [_]),
    path_values(G, effects/on(1)/class, [fruit]),
    path_values(G, effects/on(1)/name, []).

test(intersection_generalises_a_class_to_the_least_common_ancestor,
     [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    pred(on(banana_1, floor), PB),
    frame_new(action, a1, [effects=[PA]]),
    frame_subclass(a1, falls, G),
    frame_new(action, a2, [effects=[PB]]),
    frame_intersection(G, a2),
    path_values(G, effects/on(1)/class, [fruit]),
    path_values(G, effects/on(1)/name, []).

test(intersection_leaves_the_instance_alone, [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    pred(on(banana_1, floor), PB),
    frame_new(action, a1, [effects=[PA]]),
    frame_subclass(a1, falls, G),
    frame_new(action, a2, [effects=[PB]]),
    frame_intersection(G, a2),
    path_values(a1, effects/on(1)/name, [apple_1]),
    path_values(a2, effects/on(1)/name, [banana_1]),
    path_values(a2, effects/on(1)/class, [banana]).

test(intersection_drops_a_predicate_without_a_common_argument,
     [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    pred(at_house(jack), PJ),
    pred(on(remote_1, bookshelf), PR),
    frame_new(action, a1, [effects=[PA, PJ]]),
    frame_subclass(a1, things, G),
    frame_new(action, a2, [effects=[PR, PJ]]),
    frame_intersection(G, a2),
    path_values(G, effects/at_house(1)/name, [jack]),
    path_values(G, effects/on(1)/class, []),
    frame_values(G, effects, [_]).

test(an_action_that_would_keep_no_effect_keeps_what_it_had,
     [setup(fresh), cleanup(kb_close)]) :-
    pred(on(apple_1, floor), PA),
    pred(at_house(jack), PJ),
    frame_new(event, e1, [action=new(action, [effects=[PA]])]),
    frame_subclass(e1, apple_falls, G),
    frame_new(event, e2, [action=new(action, [effects=[PJ]])]),
    frame_intersection(G, e2),
    frame_values(G, action, [_]),
    path_values(G, action/effects/on(1)/name, [apple_1]),
    path_values(G, action/effects/on(2)/name, [floor]),
    path_values(G, action/effects/at_house(1)/name, []).

test(intersection_keeps_what_nested_frames_share, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(event, e1, [end_time=new(time, [hour=8, weekday=monday]),
                          end_location=new(location, [room_name=hall])]),
    frame_subclass(e1, visit, G),
    frame_new(event, e2, [end_time=new(time, [hour=9, weekday=monday]),
                          end_location=new(location, [room_name=kitchen])]),
    frame_intersection(G, e2),
    path_values(G, end_time/weekday, [monday]),
    path_values(G, end_time/hour, []),
    path_values(G, end_location/room_name, []).

		 /*******************************
		 *          INDUCTION           *
		 *******************************/

test(induced_rule_has_no_calendar_or_start_conditions, [setup(fresh), cleanup(kb_close)]) :-
    jack_visits(G, _, _),
    frame_get(G, end_time, T),
    rdr_rule(T, _, 1, TConds, match),
    TConds \== [],
    forall(member(match(S), TConds), \+ memberchk(S, [year, month, day, minute])),
    rdr_rule(G, _, 1, GConds, match),
    memberchk(match(end_time), GConds),
    \+ memberchk(match(start_time), GConds),
    \+ memberchk(match(start_location), GConds).

test(inducing_again_with_the_same_case_adds_no_rule, [setup(fresh), cleanup(kb_close)]) :-
    jack_visits(G, _, E2),
    frame_get(G, end_time, T),
    rule_count(G, NG), rule_count(T, NT),
    induce_policy(G, E2),
    rule_count(G, NG), rule_count(T, NT).

		 /*******************************
		 *          EXCEPTIONS          *
		 *******************************/

% mia comes on a Tuesday two hours later: the name, the weekday and the
% hour differ (and the day and minute, which are never conditions).
test(exception_paths_rank_the_name_of_an_effects_argument_first,
     [setup(fresh), cleanup(kb_close), First == action/effects/at_house(1)/name]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-10', '10':'45', E2),
    memory_type(jack_visits, G, _),
    exception_paths(G, E2, [First|_]).

test(exception_paths_rank_the_weekday_before_the_hour, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-10', '10':'45', E2),
    memory_type(jack_visits, G, _),
    exception_paths(G, E2, Paths),
    once(nth1(IW, Paths, end_time/weekday)),
    once(nth1(IH, Paths, end_time/hour)),
    IW < IH.

test(exception_paths_leave_out_unconditioned_slots, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-10', '10':'45', E2),
    memory_type(jack_visits, G, _),
    exception_paths(G, E2, Paths),
    Paths \== [],
    forall(member(P, Paths),
           \+ ( member(S, [year, month, day, minute, start_time, start_location]),
                path_has_slot(P, S) )).

test(exception_paths_are_where_the_case_differs, [setup(fresh), cleanup(kb_close), Paths == []]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', '08':'40', E2),
    memory_type(jack_visits, G, _),
    exception_paths(G, E2, Paths).

path_has_slot(S, S) :- !.
path_has_slot(A/B, S) :- ( B == S -> true ; path_has_slot(A, S) ).

test(specialise_adds_an_exception_on_the_most_telling_path,
     [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-10', '10':'45', E2),
    memory_type(jack_visits, G, _),
    frames_match(G, E2, match, Path),
    specialise(G, E2, Path),
    last(Path, Fired),
    rdr_rule(G, Id, Fired, [differs(action/effects/at_house(1)/name)], no_match),
    rdr_cornerstone(G, Id, E2),
    frames_match(G, E2, no_match, _),
    frames_match(G, E1, match, _).

		 /*******************************
		 *     RULES AND CORNERSTONES   *
		 *******************************/

% The induced rule of jack_visits has jack's second visit as its
% cornerstone.  An exception under the rule that fires for him that also
% holds for him (his visits are in the hallway) would make him no_match.
test(try_rule_refuses_a_rule_that_changes_a_cornerstones_conclusion,
     [setup(fresh), cleanup(kb_close)]) :-
    jack_visits(G, _, E2),
    rdr_cornerstone(G, _, E2),
    frames_match(G, E2, match, Path),
    last(Path, Fired),
    visits(mia, '2026-03-10', '10':'45', E3),
    rule_count(G, N),
    \+ try_rule(G, Fired, [match(end_location)], no_match, E3),
    rule_count(G, N),
    \+ rdr_rule(G, _, _, [match(end_location)], no_match),
    frames_match(G, E2, match, _).

test(try_rule_adds_a_rule_no_cornerstone_objects_to, [setup(fresh), cleanup(kb_close)]) :-
    jack_visits(G, _, E2),
    frames_match(G, E2, match, Path),
    last(Path, Fired),
    visits(mia, '2026-03-10', '10':'45', E3),
    try_rule(G, Fired, [differs(end_time/weekday)], no_match, E3),
    rdr_rule(G, Id, Fired, [differs(end_time/weekday)], no_match),
    cornerstones(G, Id, [E3]),
    frames_match(G, E3, no_match, _),
    frames_match(G, E2, match, _).

test(case_signature_is_what_a_policy_can_see, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    visits(jack, '2026-03-09', '08':'40', E2),
    visits(jack, '2026-03-09', '15':'40', E3),
    case_signature(E1, S1),
    case_signature(E2, S2),
    case_signature(E3, S3),
    S1 == S2,
    S1 \== S3,
    case_signature(none, none).

test(existing_rule_gains_no_cornerstone_for_the_same_case_twice,
     [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    memory_type(jack_visits, G, _),
    own_policy(G),
    try_rule(G, 1, [match(end_location)], match, E1),
    try_rule(G, 1, [match(end_location)], match, E1),
    findall(Id, rdr_rule(G, Id, 1, [match(end_location)], match), [Id]),
    cornerstones(G, Id, [E1]).

test(existing_rule_gains_no_cornerstone_for_an_equal_case,
     [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', '08':'40', E2),
    memory_type(jack_visits, G, _),
    own_policy(G),
    try_rule(G, 1, [match(end_location)], match, E1),
    try_rule(G, 1, [match(end_location)], match, E2),
    findall(Id, rdr_rule(G, Id, 1, [match(end_location)], match), [Id]),
    cornerstones(G, Id, [E1]).

test(existing_rule_gains_a_cornerstone_for_a_distinct_case,
     [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', '15':'40', E3),
    memory_type(jack_visits, G, _),
    own_policy(G),
    try_rule(G, 1, [match(end_location)], match, E1),
    try_rule(G, 1, [match(end_location)], match, E3),
    findall(Id, rdr_rule(G, Id, 1, [match(end_location)], match), [Id]),
    cornerstones(G, Id, Cs),
    msort([E1, E3], Cs).

test(affected_cases_are_the_cornerstones_the_conditions_hold_for,
     [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08':'40', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', '15':'40', E3),
    memory_type(jack_visits, G, _),
    own_policy(G),
    try_rule(G, 1, [match(end_location)], match, E1),
    try_rule(G, 1, [match(end_location)], match, E3),
    affected_cases(G, [differs(end_time/hour)], [E3]),
    affected_cases(G, [match(end_location)], Both),
    msort([E1, E3], Both).

:- end_tests(induction).
