% Unit tests of policies.pl and policy_support.pl: policies run as clauses.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(policies).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(scenario).
:- use_module(events).
:- use_module(matching, [own_policy/1, condition_holds/3, policy_of/2]).
:- use_module(policies).
:- use_module(episodic, [memory_train/2, memory_type/3]).

background_clauses([
    scenario(policies_units, "background of the policies unit tests"),
    region(hallway),
    object(apple_1, apple), object(banana_1, banana), object(glass_1, glass),
    object(jack, friend), object(mia, friend), object(anna, occupant),
    subclass(apple, fruit), subclass(banana, fruit),
    subclass(friend, person), subclass(occupant, person),
    critical_class(hospitality, 1, none),
    critical_state(hospitality, at_house(P), [isa(P, person), \+ holding(P, _)])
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

% Someone comes at Time and leaves an hour later.
visits(Who, Date, HH, E) :-
    format(atom(T1), '~wT~w:40:00', [Date, HH]),
    atom_number(HH, H), H1 is H + 1,
    format(atom(T2), '~wT~|~`0t~d~2+:40:00', [Date, H1]),
    ev(T1, hallway, [at_house(Who)], E),
    ev(T2, hallway, [not(at_house(Who))], _).

% apple_1_object: an object frame of class fruit with the name apple_1 and
% a policy of its own, the default object policy (match(class)) with the
% exception `if differs(name) then no_match`.
apple_1_object :-
    frame_define(apple_1_object, [object], []),
    frame_set(apple_1_object, class, [fruit]),
    frame_set(apple_1_object, name, [apple_1]),
    own_policy(apple_1_object),
    rdr_add(apple_1_object, 2, [differs(name)], no_match, o_banana_1, _).

% rdr_eval/5 with the conditions of matching.pl, for Frame (once: rdr_eval/5
% leaves a choicepoint, as the rdr suite shows)
eval(P, F, Case, K, Rule) :-
    once(rdr_eval(P, matching:condition_holds(F), Case, K, Path)),
    last(Path, Rule).

agrees(P, F, Case) :-
    policy_call(P, F, Case, K1, R1),
    eval(P, F, Case, K2, R2),
    K1-R1 == K2-R2.

compiled_clauses(P, N) :-
    policy_module(P, M),
    Head =.. [P, _, _, _, _],
    (   current_predicate(M:P/4)
    ->  aggregate_all(count, clause(M:Head, _), N)
    ;   N = 0
    ).

		 /*******************************
		 *       CALLING A POLICY       *
		 *******************************/

test(policy_call_gives_the_conclusion_and_rule_of_rdr_eval, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_apple_1, match, 2),
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    policy_call(apple_1_object, apple_1_object, o_glass_1, no_match, 1),
    forall(member(C, [o_apple_1, o_banana_1, o_glass_1, o_jack]),
           agrees(apple_1_object, apple_1_object, C)).

% jack_visits is made from jack's Monday morning visit, mia's visit
% specialises it (an exception on the name), and a later Monday visit of
% jack generalises it: its policy has a default, the inherited rule, an
% exception and the induced rule.
test(policy_call_agrees_with_rdr_eval_on_a_learned_policy, [setup(fresh), cleanup(kb_close)]) :-
    visits(jack, '2026-03-02', '08', E1),
    memory_train(E1, jack_visits),
    visits(mia, '2026-03-03', '10', E2),
    memory_train(E2, mia_visits),
    visits(jack, '2026-03-09', '08', E3),
    % once: with two types matching, memory_recall/2 (called by
    % memory_train/2) leaves a choicepoint (see the recall suite)
    once(memory_train(E3, jack_visits)),
    memory_type(jack_visits, G, 2),
    aggregate_all(count, rdr_rule(G, _, _, _, _), NRules),
    NRules >= 4,
    visits(jack, '2026-03-16', '15', E4),
    visits(mia, '2026-03-17', '08', E5),
    visits(anna, '2026-03-18', '08', E6),
    findall(K, ( member(C, [E1, E2, E3, E4, E5, E6]),
                 agrees(G, G, C),
                 policy_call(G, G, C, K, _) ), Ks),
    Ks == [match, no_match, match, match, no_match, no_match].

test(inherited_policy_is_run_for_the_frame_given, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(object, some_fruit, [class=fruit]),
    frame_new(object, some_person, [class=person]),
    policy_of(some_fruit, object),
    policy_call(object, some_fruit, o_apple_1, match, 2),
    policy_call(object, some_person, o_apple_1, no_match, 1),
    policy_call(object, some_person, o_jack, match, 2).

test(policy_call_of_an_unknown_policy, [setup(fresh), cleanup(kb_close),
                                        throws(error(existence_error(policy, nothing_here), _))]) :-
    policy_call(nothing_here, o_apple_1, o_apple_1, _, _).

test(policy_module_is_named_after_the_policy, [M == 'policy:jack_visits']) :-
    policy_module(jack_visits, M).

		 /*******************************
		 *         RECOMPILING          *
		 *******************************/

test(rdr_add_recompiles_the_policy, [setup(fresh), cleanup(kb_close)]) :-
    frame_define(apple_1_object, [object], []),
    frame_set(apple_1_object, class, [fruit]),
    frame_set(apple_1_object, name, [apple_1]),
    own_policy(apple_1_object),
    policy_call(apple_1_object, apple_1_object, o_banana_1, match, 2),
    compiled_clauses(apple_1_object, 2),
    rdr_add(apple_1_object, 2, [differs(name)], no_match, o_banana_1, Id),
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, Id),
    compiled_clauses(apple_1_object, 3).

test(rdr_remove_recompiles_the_policy, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, Id),
    rdr_remove(apple_1_object, Id),
    policy_call(apple_1_object, apple_1_object, o_banana_1, match, 2).

test(a_new_cornerstone_changes_no_conclusion, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    rdr_add_cornerstone(apple_1_object, 3, o_glass_1, o_glass_1),
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    compiled_clauses(apple_1_object, 3).

test(policies_reset_forgets_the_compiled_clauses, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    compiled_clauses(apple_1_object, 3),
    policies_reset,
    compiled_clauses(apple_1_object, 0).

test(a_reset_policy_is_compiled_again_when_called, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    policies_reset,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    policy_call(apple_1_object, apple_1_object, o_apple_1, match, 2),
    compiled_clauses(apple_1_object, 3).

% A policy deleted and made again under the same name (a type forgotten and
% learned again) runs its new rules, not the clauses compiled before.
test(a_policy_made_again_runs_its_new_rules, [setup(fresh), cleanup(kb_close)]) :-
    apple_1_object,
    policy_call(apple_1_object, apple_1_object, o_banana_1, no_match, 3),
    rdr_delete(apple_1_object),
    rdr_new(apple_1_object, match, 'everything matches'),
    policy_call(apple_1_object, apple_1_object, o_banana_1, match, 1),
    compiled_clauses(apple_1_object, 1).

:- end_tests(policies).
