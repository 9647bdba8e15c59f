% Unit tests of training.pl: the frame-level training API, in both modes.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(training).

:- use_module(library(lists)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(training).
:- use_module(episodic, [generic_frames/2]).
:- use_module(matching, [condition_holds/3]).

tr_fresh :-
    kb_open_memory([]).

% A time frame: weekday, part of day and hour.
tr_time(Day, Part, Hour, T) :-
    frame_new(time, T, [weekday=Day, part_of_day=Part, hour=Hour]).

% Monday mornings: started from one at nine, trained on one at ten.
tr_mornings(Mode) :-
    tr_time(monday, morning, 9, E),
    training_start(E, monday_mornings),
    tr_time(monday, morning, 10, P),
    training_train(monday_mornings, P, match, [mode(Mode)]).

tr_ask(Day, Part, Hour, C) :-
    tr_time(Day, Part, Hour, T),
    training_ask(monday_mornings, T, C).

test(a_started_type_matches_nothing, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_time(monday, morning, 9, E),
    training_start(E, monday_mornings),
    training_ask(monday_mornings, E, no_match),
    findall(Id, rdr_rule(monday_mornings, Id, _, _, _), [_]).

test(one_positive_generalises, [setup(tr_fresh), cleanup(kb_close),
                                forall(training_mode(Mode))]) :-
    tr_mornings(Mode),
    % the hour was dropped, the weekday and part of day kept
    frame_own_values(monday_mornings, weekday, [monday]),
    \+ frame_own_values(monday_mornings, hour, _),
    tr_ask(monday, morning, 11, match),
    tr_ask(tuesday, morning, 9, no_match),
    tr_ask(monday, evening, 9, no_match).

% The project's induced rule goes under the default; the thesis's under
% the last rule that fired, which for a started type is the default too.
test(the_induced_rule, [setup(tr_fresh), cleanup(kb_close),
                        forall(training_mode(Mode))]) :-
    tr_mornings(Mode),
    rdr_root(monday_mornings, Root),
    rdr_rule(monday_mornings, _, Root, Conds, match),
    msort(Conds, [match(part_of_day), match(weekday)]).

% A Monday morning labelled no_match (a misclassified example): the
% thesis adds the exception `if <the rule's conditions> then no_match`
% (6.2.3.1), so Monday mornings stop matching; the project finds no leaf
% where it differs and leaves the policy as it was.
test(a_wrong_match_in_thesis_mode, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_mornings(thesis),
    tr_time(monday, morning, 8, N),
    training_train(monday_mornings, N, no_match, [mode(thesis)]),
    tr_ask(monday, morning, 11, no_match),
    % a correct example after it goes under the exception that fired
    tr_time(monday, morning, 7, P),
    training_train(monday_mornings, P, match, [mode(thesis)]),
    tr_ask(monday, morning, 11, match).

test(a_wrong_match_in_project_mode, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_mornings(project),
    tr_time(monday, morning, 8, N),
    training_train(monday_mornings, N, no_match, [mode(project)]),
    tr_ask(monday, morning, 11, match).

% A negative the policy rejects already changes nothing, in either mode.
test(a_rejected_negative_changes_nothing, [setup(tr_fresh), cleanup(kb_close),
                                           forall(training_mode(Mode))]) :-
    tr_mornings(Mode),
    findall(R-C, rdr_rule(monday_mornings, R, _, C, _), Before),
    tr_time(tuesday, morning, 9, N),
    training_train(monday_mornings, N, no_match, [mode(Mode)]),
    findall(R-C, rdr_rule(monday_mornings, R, _, C, _), After),
    Before == After.

% changed(C) says whether a step changed anything: a negative the policy
% rejects leaves everything; a first positive changes the type
test(changed_says_whether_a_step_changed_anything, [setup(tr_fresh), cleanup(kb_close),
                                                    forall(training_mode(Mode))]) :-
    tr_time(monday, morning, 9, E),
    training_start(E, monday_mornings),
    tr_time(monday, morning, 10, P),
    training_train(monday_mornings, P, match, [mode(Mode), changed(C1)]),
    C1 == true,
    tr_time(tuesday, morning, 9, N),
    training_train(monday_mornings, N, no_match, [mode(Mode), changed(C2)]),
    C2 == false.

test(ask_a_list, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_mornings(project),
    tr_time(monday, morning, 11, A),
    tr_time(tuesday, morning, 11, B),
    training_ask_list(monday_mornings, [A, B, A], [match, no_match, match]).

test(ask_a_list_of_no_frames, [setup(tr_fresh), cleanup(kb_close),
                               error(type_error(list(atom), foo))]) :-
    tr_mornings(project),
    training_ask_list(monday_mornings, foo, _).

% a restarted type is the type started from the new exemplar: nothing of
% its training is left, and no frame of the old one
test(restart_starts_again, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_mornings(project),
    tr_ask(monday, morning, 11, match),
    generic_frames(monday_mornings, Old),
    tr_time(friday, evening, 20, E),
    training_restart(monday_mornings, E),
    tr_ask(monday, morning, 11, no_match),
    tr_ask(friday, evening, 20, no_match),
    frame_own_values(monday_mornings, weekday, [friday]),
    findall(Id, rdr_rule(monday_mornings, Id, _, _, _), [_]),
    generic_frames(monday_mornings, New),
    length(Old, N), length(New, N).

test(restart_a_type_never_started, [setup(tr_fresh), cleanup(kb_close),
                                    error(existence_error(training_type, nothing))]) :-
    tr_time(friday, evening, 20, E),
    training_restart(nothing, E).

test(leaf_values_in_the_order_of_the_frames, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_time(monday, morning, 9, A),
    frame_new(time, B, [weekday=tuesday, hour=9]),
    training_leaf_values([A, B], PVs),
    PVs == [[hour]-[[9], [9]], [part_of_day]-[[morning], []], [weekday]-[[monday], [tuesday]]].

test(leaf_paths_as_segments, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, O, [name=glass_1, class=glass]),
    frame_new(predicate, P, [name=broken, arity=1, arguments=[O], negated=false]),
    frame_new(action, A, [name=breaks, effects=[P]]),
    frame_new(event, E, [action=A]),
    training_leaf_values([E], PVs),
    memberchk([action, effects, broken(1), class]-[[glass]], PVs),
    memberchk([action, effects, broken, arity]-[[1]], PVs),
    memberchk([action, name]-[[breaks]], PVs).

test(leaf_values_once_for_each_item, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, R, [name=robbie, class=robot]),
    frame_new(object, B1, [name=beer_1, class=beer]),
    frame_new(object, B2, [name=beer_4, class=beer]),
    frame_new(predicate, H1, [name=holding, arity=2, arguments=[R, B1], negated=false]),
    frame_new(predicate, H2, [name=holding, arity=2, arguments=[R, B2], negated=false]),
    frame_new(predicate, H3, [name=holding, arguments=[R, B2], negated=false]),
    frame_new(action, A1, [name=fetches, effects=[H1, H2]]),
    frame_new(action, A2, [name=fetches, effects=[H1, H3]]),
    training_leaf_values([A1, A2], PVs),
    memberchk([effects, holding(2), class]-[[beer, beer], [beer, beer]], PVs),
    memberchk([effects, holding, arity]-[[2, 2], [2]], PVs).

% Of two like items, the type is intersected with the one that keeps the
% most: a robot that noise left without its class does not take the class
% from the type while the other item has it (both are alike by name).
test(an_item_pairs_with_the_one_that_keeps_most, [setup(tr_fresh), cleanup(kb_close)]) :-
    forall(member(Type-Items, [ fetch_a-[robbie-none-beer_2, robbie-robot-beer_3],
                                 fetch_b-[robbie-robot-beer_3, robbie-none-beer_2] ]),
           ( tr_fetch([robbie-robot-beer_1], E0),
             training_start(E0, Type),
             tr_fetch(Items, E1),
             training_train(Type, E1, match, []),
             training_leaf_values([Type], PVs),
             memberchk([action, effects, holding(1), class]-[[robot]], PVs),
             memberchk([action, effects, holding(1), name]-[[robbie]], PVs),
             memberchk([action, effects, holding(2), class]-[[beer]], PVs) )).

% An event whose action's effects are holding(Robot, Beer) for each
% Name-Class-Beer (Class none: the robot has no class)
tr_fetch(Items, E) :-
    findall(H, ( member(Name-Class-Beer, Items),
                 (   Class == none
                 ->  frame_new(object, R, [name=Name])
                 ;   frame_new(object, R, [name=Name, class=Class])
                 ),
                 frame_new(object, B, [name=Beer, class=beer]),
                 frame_new(predicate, H, [name=holding, arity=2, arguments=[R, B],
                                          negated=false]) ), Hs),
    frame_new(action, A, [name=fetches, effects=Hs]),
    frame_new(event, E, [action=A]).

test(a_copy_with_paths_removed_and_set, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, R, [name=robbie, class=robot]),
    frame_new(object, B, [name=beer_1, class=beer]),
    frame_new(predicate, H, [name=holding, arity=2, arguments=[R, B], negated=false]),
    frame_new(action, A, [name=fetches, effects=[H]]),
    frame_new(time, T, [weekday=friday, part_of_day=evening]),
    frame_new(location, L, [room_name=hallway]),
    frame_new(event, E, [action=A, end_time=T, end_location=L]),
    training_with(E, [[end_time, part_of_day]-[], [action, effects, holding(2), name]-[],
                      [action, effects, holding, arity]-[],
                      [end_time, weekday]-[tuesday], [end_time, hour]-[19],
                      [action, effects, holding(1), class]-[person]], C),
    training_leaf_values([E, C], PVs),
    memberchk([end_time, part_of_day]-[[evening], []], PVs),
    memberchk([end_time, weekday]-[[friday], [tuesday]], PVs),
    memberchk([end_time, hour]-[[], [19]], PVs),
    memberchk([action, effects, holding(2), name]-[[beer_1], []], PVs),
    memberchk([action, effects, holding(2), class]-[[beer], [beer]], PVs),
    memberchk([action, effects, holding(1), name]-[[robbie], [robbie]], PVs),
    memberchk([action, effects, holding(1), class]-[[robot], [person]], PVs),
    memberchk([action, effects, holding, arity]-[[2], []], PVs),
    % the frames a path does not go into are shared, the instance is as it was
    frame_get(C, action, CA), frame_get(CA, effects, CH), CH \== H,
    frame_get(CH, arguments, [CR, CB]), CR \== R, CB \== B,
    frame_get(C, end_location, L),
    frame_get(T, part_of_day, evening),
    frame_get(T, weekday, friday),
    frame_get(R, class, robot).

test(a_copy_with_two_values_for_one, [setup(tr_fresh), cleanup(kb_close),
                                      error(domain_error(values_of_one, [hour]-[7, 8]))]) :-
    frame_new(time, T, [weekday=friday, hour=19]),
    training_with(T, [[hour]-[7, 8]], _).

test(a_copy_with_one_value_once_for_each_item, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(time, T, [weekday=friday, hour=19]),
    training_with(T, [[hour]-[7, 7]], C),
    frame_get(C, hour, 7).

test(a_copy_with_an_edit_that_is_no_pair, [setup(tr_fresh), cleanup(kb_close),
                                           error(type_error(pair, [hour]))]) :-
    frame_new(time, T, [weekday=friday, hour=19]),
    training_with(T, [[hour]], _).

test(a_copy_of_a_generic, [setup(tr_fresh), cleanup(kb_close),
                           error(domain_error(instance_frame, time))]) :-
    training_with(time, [], _).

test(only_wrong_conclusions_change_a_thesis_policy, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_mornings(thesis),
    findall(R-C, rdr_rule(monday_mornings, R, _, C, _), Before),
    tr_time(monday, morning, 11, P),
    training_train(monday_mornings, P, match, [mode(thesis)]),
    findall(R-C, rdr_rule(monday_mornings, R, _, C, _), After),
    Before == After.

% In the thesis a value that differs is dropped, a list as a set; a class
% too (the project would keep the least common ancestor).
test(thesis_intersection_drops_what_differs, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, A, [name=apple_1, class=apple]),
    frame_new(object, B, [name=banana_1, class=banana]),
    training_start(A, fruit_seen),
    training_train(fruit_seen, B, match, [mode(thesis)]),
    \+ frame_own_values(fruit_seen, class, _),
    \+ frame_own_values(fruit_seen, name, _).

% A list is intersected as a set (algorithm 42): each frame pairs with the
% first frame of the other list it shares something with, so the table
% pairs with the table, not with the first object of the list.
test(thesis_list_items_pair_with_what_they_share, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, G1, [name=glass_1, class=glass]),
    frame_new(object, T1, [name=table_1, class=table]),
    frame_new(predicate, P1, [name=on, arity=2, arguments=[G1, T1], negated=false]),
    frame_new(object, G2, [name=glass_2, class=glass]),
    frame_new(object, T2, [name=table_2, class=table]),
    frame_new(predicate, P2, [name=on, arity=2, arguments=[G2, T2], negated=false]),
    training_start(P1, glass_on_table),
    training_train(glass_on_table, P2, match, [mode(thesis)]),
    frame_get(glass_on_table, arguments, [A, B]),
    frame_get(A, class, glass),
    frame_get(B, class, table),
    \+ frame_own_values(A, name, _).

% An argument that shares nothing with its partner leaves no generic copy
% behind: the pair is tried before the copy is made.
test(thesis_leaves_no_empty_copy, [setup(tr_fresh), cleanup(kb_close)]) :-
    frame_new(object, G1, [name=glass_1, class=glass]),
    frame_new(predicate, P1, [name=broken, arity=1, arguments=[G1], negated=false]),
    frame_new(object, C2, [name=cup_2, class=cup]),
    frame_new(predicate, P2, [name=broken, arity=1, arguments=[C2], negated=false]),
    training_start(P1, something_broken),
    findall(F, frame_exists(F), Before),
    training_train(something_broken, P2, match, [mode(thesis)]),
    findall(F, frame_exists(F), After),
    subtract(After, Before, New),
    forall(member(F, New), \+ sub_atom(F, _, _, _, '_g')).

test(a_type_is_started_once, [setup(tr_fresh), cleanup(kb_close),
                              error(permission_error(create, frame, monday_mornings))]) :-
    tr_mornings(project),
    tr_time(monday, morning, 9, E),
    training_start(E, monday_mornings).

test(an_unknown_type, [setup(tr_fresh), cleanup(kb_close),
                       error(existence_error(training_type, nothing_here))]) :-
    tr_time(monday, morning, 9, E),
    training_ask(nothing_here, E, _).

test(a_generic_frame_not_started_is_no_type, [setup(tr_fresh), cleanup(kb_close),
                                              error(existence_error(training_type, time))]) :-
    tr_time(monday, morning, 9, E),
    training_train(time, E, match, []).

test(an_unknown_mode, [setup(tr_fresh), cleanup(kb_close),
                       error(domain_error(training_mode, greedy))]) :-
    tr_mornings(project),
    tr_time(monday, morning, 9, E),
    training_train(monday_mornings, E, match, [mode(greedy)]).

test(a_bad_label, [setup(tr_fresh), cleanup(kb_close),
                   error(domain_error(oneof([match, no_match]), maybe))]) :-
    tr_mornings(project),
    tr_time(monday, morning, 9, E),
    training_train(monday_mornings, E, maybe, []).


% Who lies down in which bed, on a Friday evening at Hour: an event whose
% action's effect is lying_in(Who, Bed) (and its precondition the negation).
tr_bedtime(Who, Bed, Hour, E) :-
    frame_new(object, P, [name=Who, class=resident]),
    frame_new(object, B, [name=Bed, class=bed]),
    tr_lying_in(P, B, true, Out),
    tr_lying_in(P, B, false, In),
    frame_new(action, A, [name=lies_down, preconditions=[Out], effects=[In]]),
    tr_time(friday, evening, Hour, T),
    frame_new(event, E, [action=A, end_time=T]).

tr_lying_in(P, B, Negated, F) :-
    frame_new(predicate, F, [name=lying_in, arity=2, arguments=[P, B], negated=Negated]).

% Harold's bedtimes, in one bed or another, trained on the first N
tr_harold(N) :-
    tr_bedtime(harold, bed_1, 21, E),
    training_start(E, harold_goes_to_bed),
    forall(( between(1, N, K), Bed is K mod 3 + 1, Hour is 20 + K mod 4 ),
           ( atom_concat(bed_, Bed, BedName),
             tr_bedtime(harold, BedName, Hour, P),
             training_train(harold_goes_to_bed, P, match, [mode(project)]) )).

tr_ask_bedtime(Who, C) :-
    tr_bedtime(Who, bed_9, 22, F),
    training_ask(harold_goes_to_bed, F, C).

% The object policy of 4.4.1 tests a resident by class: after two
% positives Harold's type matches Margaret's bedtime too; once it holds
% three distinct cases, all Harold's, who lies down is a condition (the
% bed, which varied, is not)
test(the_same_individual_in_every_occurrence_is_a_condition,
     [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_harold(2),
    tr_ask_bedtime(margaret, match),
    tr_bedtime(harold, bed_2, 23, P),
    training_train(harold_goes_to_bed, P, match, [mode(project)]),
    tr_ask_bedtime(margaret, no_match),
    tr_ask_bedtime(harold, match).

% ... until an occurrence with another resident is trained on: then the
% type is about residents, and Margaret's bedtime matches again
test(another_individual_undoes_the_condition, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_harold(5),
    tr_ask_bedtime(margaret, no_match),
    tr_bedtime(walter, bed_1, 21, P),
    training_train(harold_goes_to_bed, P, match, [mode(project)]),
    tr_ask_bedtime(margaret, match).

% The condition is another(Path): a case with another individual there,
% not one without the effect (differs(Path) holds for both)
test(another_needs_a_value_at_the_path, [setup(tr_fresh), cleanup(kb_close)]) :-
    tr_harold(5),
    Path = action/effects/lying_in(1)/name,
    tr_bedtime(margaret, bed_1, 21, M),
    condition_holds(harold_goes_to_bed, M, another(Path)),
    frame_new(object, P, [name=margaret, class=resident]),
    frame_new(predicate, Asleep, [name=asleep, arity=1, arguments=[P], negated=false]),
    frame_new(action, A, [name=lies_down, effects=[Asleep]]),
    frame_new(event, E, [action=A]),
    condition_holds(harold_goes_to_bed, E, differs(Path)),
    \+ condition_holds(harold_goes_to_bed, E, another(Path)).

:- end_tests(training).
