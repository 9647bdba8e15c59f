% Unit tests of explain.pl: why a recall came out as it did.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(explain).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(scenario).
:- use_module(events).
:- use_module(recall, [memory_recall/2]).
:- use_module(explain).
:- use_module(episodic, [memory_train/2, memory_forget_type/1]).

background_clauses([
    scenario(explain_units, "background of the explain unit tests"),
    region(hallway), region(kitchen),
    object(jack, friend), object(mia, friend), object(glass_1, glass),
    object(floor, floor),
    subclass(friend, person),
    critical_class(hazard, 1, none),
    critical_class(hospitality, 2, none),
    critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]),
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

% A friend comes at 08:40 on a Monday and leaves an hour later.
visits(Friend, Date, E) :-
    format(atom(T1), '~wT08:40:00', [Date]),
    format(atom(T2), '~wT09:40:00', [Date]),
    ev(T1, hallway, [at_house(Friend)], E),
    ev(T2, hallway, [not(at_house(Friend))], _).

% friend_visits, generalised from jack's visit and mia's: its effect is
% at_house of a friend, whoever it is.
friend_visits :-
    visits(jack, '2026-03-02', E1),
    memory_train(E1, friend_visits),
    visits(mia, '2026-03-09', E2),
    memory_train(E2, friend_visits).

explained(Recall, Lines) :-
    memory_explain(Recall, Lines).

mentions(Lines, Text) :-
    member(L, Lines), sub_atom(L, _, _, _, Text), !.

		 /*******************************
		 *     A RECALL IS A VALUE      *
		 *******************************/

% Regression: the old engine explained with a global variable holding the
% last recalled event, so an earlier recall was explained with the values
% of the latest event.
test(an_earlier_recall_is_explained_with_its_own_event, [setup(fresh), cleanup(kb_close)]) :-
    friend_visits,
    visits(jack, '2026-03-16', E1),
    memory_recall(E1, R1),
    visits(mia, '2026-03-23', E2),
    memory_recall(E2, R2),
    explained(R2, _),
    explained(R1, Lines),
    mentions(Lines, 'this event: at_house(jack)'),
    \+ mentions(Lines, mia).

test(the_latest_recall_is_explained_with_its_own_event, [setup(fresh), cleanup(kb_close)]) :-
    friend_visits,
    visits(jack, '2026-03-16', E1),
    memory_recall(E1, R1),
    visits(mia, '2026-03-23', E2),
    memory_recall(E2, R2),
    explained(R1, _),
    explained(R2, Lines),
    mentions(Lines, 'this event: at_house(mia)'),
    \+ mentions(Lines, jack).

test(explaining_a_recall_again_gives_the_same_lines, [setup(fresh), cleanup(kb_close)]) :-
    friend_visits,
    visits(jack, '2026-03-16', E1),
    memory_recall(E1, R1),
    explained(R1, Lines1),
    visits(mia, '2026-03-23', E2),
    memory_recall(E2, R2),
    explained(R2, _),
    explained(R1, Lines2),
    Lines1 == Lines2.

		 /*******************************
		 *        WHAT IS SHOWN         *
		 *******************************/

test(explanation_names_the_type_the_collection_and_the_rules,
     [setup(fresh), cleanup(kb_close)]) :-
    friend_visits,
    visits(jack, '2026-03-16', E),
    memory_recall(E, R),
    explained(R, [Head|Lines]),
    Head == 'friend_visits recalled from the semantic collection by the policy of friend_visits',
    mentions(Lines, 'r1: if true then no_match'),
    mentions(Lines, 'r2: if [match(action)] then match'),
    mentions(Lines, 'effects: at_house(a friend)').

test(explanation_of_an_episodic_recall, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', E1),
    memory_train(E1, jack_visits),
    visits(jack, '2026-03-09', E),
    memory_recall(E, R),
    explained(R, [Head|_]),
    Head == 'jack_visits recalled from the episodic collection by the policy of event'.

test(explanation_of_a_recall_without_candidates,
     [setup(fresh), cleanup(kb_close),
      Lines == ['no type shares an effect with this event: a new type']]) :-
    visits(jack, '2026-03-02', E),
    memory_recall(E, R),
    explained(R, Lines).

% jack_visits is specialised when mia's visit is labelled mia_visits; with
% mia_visits forgotten, jack_visits is still a candidate for her next
% visit (it shares the effect at_house of a friend), but does not match.
test(explanation_of_candidates_without_a_match,
     [setup(fresh), cleanup(kb_close),
      Lines == ['candidates [jack_visits] share an effect, but no policy concluded match']]) :-
    visits(jack, '2026-03-02', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-09', E2),
    memory_train(E2, mia_visits),
    memory_forget_type(mia_visits),
    visits(mia, '2026-03-16', E3),
    memory_recall(E3, R3),
    R3 = recall(E3, none, [jack_visits], [], none),
    explained(R3, Lines).

test(explain_refuses_what_is_no_recall,
     [setup(fresh), cleanup(kb_close), throws(error(type_error(recall, event_1), _))]) :-
    memory_explain(event_1, _).

% memory_explain/2 is det: no choicepoint is left.
test(explain_is_deterministic, [setup(fresh), cleanup(kb_close)]) :-
    friend_visits,
    visits(jack, '2026-03-16', E),
    memory_recall(E, R),
    call_cleanup(memory_explain(R, _), Det = true),
    Det == true.

:- end_tests(explain).
