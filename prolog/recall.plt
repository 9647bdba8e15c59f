% Unit tests of recall.pl: event types and two-phase recall.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(recall).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(kb).
:- use_module(frames).
:- use_module(scenario).
:- use_module(events).
:- use_module(matching, [frames_match/4, path_values/3]).
:- use_module(recall).
:- use_module(journal, [journal_transaction/1, journal_assert/1, journal_retract/1]).
:- use_module(episodic, [memory_train/2, memory_train/3]).

background_clauses([
    scenario(recall_units, "background of the recall unit tests"),
    region(kitchen), region(hallway),
    object(apple_1, apple), object(banana_1, banana),
    object(glass_1, glass), object(table, table), object(floor, floor),
    object(jack, friend), object(mia, friend), object(tomato_1, tomato),
    subclass(apple, fruit), subclass(banana, fruit), subclass(friend, person),
    subclass(tomato, vegetable), subclass(tomato, fruit),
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

% Something falls at Time in Room, and is picked up ten minutes later.
falls(Object, Date, Hour, Room, E) :-
    format(atom(T1), '~wT~w:40:00', [Date, Hour]),
    format(atom(T2), '~wT~w:50:00', [Date, Hour]),
    ev(T1, Room, [on(Object, floor)], E),
    ev(T2, Room, [not(on(Object, floor))], _).

% A friend comes at 08:40 on a Monday and leaves an hour later.
visits(Friend, Date, E) :-
    format(atom(T1), '~wT08:40:00', [Date]),
    format(atom(T2), '~wT09:40:00', [Date]),
    ev(T1, hallway, [at_house(Friend)], E),
    ev(T2, hallway, [not(at_house(Friend))], _).

% fruit_falls, generalised from an apple and a banana to fruit
fruit_falls :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, fruit_falls),
    falls(banana_1, '2026-03-03', '08', kitchen, E2),
    memory_train(E2, fruit_falls).

% Two types of one class each made from one visit, on Mondays at the same
% time, each from a recall made before any type existed, so that neither
% is specialised against the other: jack_visits is made first.
two_friends :-
    visits(jack, '2026-03-02', E1), memory_recall(E1, R1),
    visits(mia, '2026-03-09', E2), memory_recall(E2, R2),
    memory_train(E1, jack_visits, R1),
    memory_train(E2, mia_visits, R2).

		 /*******************************
		 *         THE INDEX            *
		 *******************************/

test(a_type_generalised_to_a_superclass_is_a_candidate, [setup(fresh), cleanup(kb_close)]) :-
    fruit_falls,
    event_type(fruit_falls, G, 2),
    % the type is indexed under fruit only, not under apple
    path_values(G, action/effects/on(1)/class, [fruit]),
    falls(apple_1, '2026-03-04', '15', hallway, E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, _, Candidates, _, _),
    Candidates == [fruit_falls].

test(a_type_sharing_no_effect_is_no_candidate, [setup(fresh), cleanup(kb_close), Candidates == []]) :-
    fruit_falls,
    visits(jack, '2026-03-09', E),
    memory_recall(E, recall(E, none, Candidates, [], none)).

test(a_type_of_another_class_is_no_candidate, [setup(fresh), cleanup(kb_close), Candidates == []]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, apple_falls),
    obs('2026-03-03T08:00:00', kitchen, [on(glass_1, table)], none),
    ev('2026-03-03T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E2),
    memory_recall(E2, recall(E2, none, Candidates, [], none)).

test(a_type_is_indexed_again_when_generalised, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, fruit_falls),
    % a banana is no apple: before generalisation it finds nothing
    falls(banana_1, '2026-03-03', '08', kitchen, E2),
    memory_recall(E2, recall(E2, none, [], [], none)),
    memory_train(E2, fruit_falls),
    falls(banana_1, '2026-03-04', '08', kitchen, E3),
    memory_recall(E3, Recall),
    recall_parts(Recall, E3, fruit_falls, [fruit_falls], _, _).

% a tomato is a vegetable first and a fruit too: a type generalised from
% an apple and a tomato to fruit is found for the next tomato
test(a_class_of_two_parents_finds_the_type_of_either, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, fruit_falls),
    falls(tomato_1, '2026-03-03', '08', kitchen, E2),
    memory_train(E2, fruit_falls),
    event_type(fruit_falls, G, 2),
    path_values(G, action/effects/on(1)/class, [fruit]),
    falls(tomato_1, '2026-03-04', '08', kitchen, E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, fruit_falls, [fruit_falls], _, _).

% The fall's effects include not(on(apple_1, table)), which shares name,
% arity, sign and first class with the picking up's not(on(apple_1,
% floor)): the second argument's class keeps the picking up out.
test(a_type_of_the_undoing_is_no_candidate, [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:40:00', kitchen, [on(apple_1, floor)], E1),
    memory_train(E1, apple_falls),
    ev('2026-03-02T08:50:00', kitchen, [not(on(apple_1, floor))], E2),
    memory_train(E2, apple_picked_up),
    obs('2026-03-03T07:00:00', kitchen, [on(apple_1, table)], none),
    ev('2026-03-03T08:40:00', kitchen, [on(apple_1, floor)], E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, apple_falls, Candidates, _, _),
    Candidates == [apple_falls].

% A memory written when the keys named the first argument's class only:
% its entries are replaced, and the type is found again.
test(old_index_entries_are_replaced, [setup(fresh), cleanup(kb_close)]) :-
    fruit_falls,
    findall(K, recall:index_(K, fruit_falls), Keys),
    Keys = [_|_],
    journal_transaction(
        ( forall(member(K, Keys), journal_retract(recall:index_(K, fruit_falls))),
          journal_assert(recall:index_(key(on, 2, false, fruit), fruit_falls)) )),
    falls(apple_1, '2026-03-04', '15', hallway, E1),
    memory_recall(E1, recall(E1, none, [], [], none)),
    event_types_reindex,
    findall(K, recall:index_(K, fruit_falls), Keys1),
    msort(Keys1, Sorted), msort(Keys, Sorted),
    falls(apple_1, '2026-03-05', '15', hallway, E2),
    memory_recall(E2, Recall),
    recall_parts(Recall, E2, fruit_falls, [fruit_falls], _, _).

		 /*******************************
		 *         COLLECTIONS          *
		 *******************************/

% fruit_falls (seen twice) is semantic; apple_in_the_afternoon (seen once,
% made from an event at the same hour in the same room as the query, so
% more like it) is episodic.  Both match the query: the semantic
% collection is evaluated first and alone.
test(semantic_collection_before_episodic, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1), memory_recall(E1, R1),
    falls(apple_1, '2026-03-03', '15', hallway, E2), memory_recall(E2, R2),
    falls(banana_1, '2026-03-04', '08', kitchen, E3), memory_recall(E3, R3),
    memory_train(E1, fruit_falls, R1),
    memory_train(E3, fruit_falls, R3),
    memory_train(E2, apple_in_the_afternoon, R2),
    falls(apple_1, '2026-03-05', '15', hallway, E),
    % both types match the event on their own
    event_type(fruit_falls, GF, 2), frames_match(GF, E, match, _),
    event_type(apple_in_the_afternoon, GA, 1), frames_match(GA, E, match, _),
    type_likeness(apple_in_the_afternoon, E, LA),
    type_likeness(fruit_falls, E, LF),
    LA > LF,
    memory_recall(E, Recall),
    recall_parts(Recall, E, Type, Candidates, Matches, Collection),
    Candidates == [apple_in_the_afternoon, fruit_falls],
    Collection == semantic,
    Type == fruit_falls,
    pairs_keys(Matches, [fruit_falls]).

test(episodic_collection_when_there_is_no_semantic_match, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, apple_falls),
    falls(apple_1, '2026-03-03', '08', kitchen, E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, apple_falls, [apple_falls], [apple_falls-_], episodic).

test(no_match_makes_no_collection, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E),
    memory_recall(E, Recall),
    Recall == recall(E, none, [], [], none).

		 /*******************************
		 *          TIE-BREAK           *
		 *******************************/

% jack_visits was made first: without the likeness rule it would win any
% tie; mia's visit shares her name with mia_visits.
test(of_two_matching_types_the_one_most_like_the_event_wins, [setup(fresh), cleanup(kb_close)]) :-
    two_friends,
    visits(mia, '2026-03-23', E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, Type, _, Matches, episodic),
    pairs_keys(Matches, Ts), msort(Ts, [jack_visits, mia_visits]),
    Type == mia_visits.

test(the_friend_who_came_is_recalled, [setup(fresh), cleanup(kb_close)]) :-
    two_friends,
    visits(jack, '2026-03-16', E),
    memory_recall(E, Recall),
    recall_parts(Recall, E, Type, _, Matches, episodic),
    length(Matches, 2),
    Type == jack_visits.

test(likeness_counts_the_shared_leaves, [setup(fresh), cleanup(kb_close)]) :-
    two_friends,
    visits(mia, '2026-03-23', E),
    type_likeness(jack_visits, E, LJ),
    type_likeness(mia_visits, E, LM),
    % mia_visits shares her name in the effect and the precondition
    LM =:= LJ + 2.

		 /*******************************
		 *          THE RECALL          *
		 *******************************/

test(recall_carries_its_event, [setup(fresh), cleanup(kb_close)]) :-
    two_friends,
    visits(jack, '2026-03-16', E1),
    visits(mia, '2026-03-23', E2),
    memory_recall(E1, R1),
    memory_recall(E2, R2),
    recall_parts(R1, X1, jack_visits, _, _, _),
    recall_parts(R2, X2, mia_visits, _, _, _),
    X1 == E1, X2 == E2.

test(training_refuses_the_recall_of_another_event,
     [setup(fresh), cleanup(kb_close), throws(error(domain_error(recall_of(_), _), _))]) :-
    visits(jack, '2026-03-02', E1), memory_recall(E1, R1),
    visits(mia, '2026-03-09', E2),
    memory_train(E2, mia_visits, R1).

test(a_type_counts_its_labelled_occurrences, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, fruit_falls),
    event_type(fruit_falls, G, 1),
    falls(banana_1, '2026-03-03', '08', kitchen, E2),
    memory_train(E2, fruit_falls),
    event_type(fruit_falls, G, 2).

test(a_type_is_made_once, [setup(fresh), cleanup(kb_close),
                           throws(error(permission_error(create, event_type, fruit_falls), _))]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, fruit_falls),
    event_type(fruit_falls, G, _),
    event_type_add(fruit_falls, G).

test(a_removed_type_is_no_candidate, [setup(fresh), cleanup(kb_close)]) :-
    falls(apple_1, '2026-03-02', '08', kitchen, E1),
    memory_train(E1, apple_falls),
    event_type_remove(apple_falls),
    \+ event_type(apple_falls, _, _),
    falls(apple_1, '2026-03-03', '08', kitchen, E),
    memory_recall(E, recall(E, none, [], [], none)).

% memory_recall/2 is det, also when several types match and the
% tie-break looks up their deciding rules.  Here jack_visits (specialised
% for mia) and mia_visits (made after it, with the default event policy)
% both match jack's second visit.
test(recall_is_deterministic, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-09', E2),
    memory_train(E2, mia_visits),
    visits(jack, '2026-03-16', E),
    call_cleanup(memory_recall(E, recall(E, jack_visits, _, [_, _], episodic)), Det = true),
    Det == true.

:- end_tests(recall).
