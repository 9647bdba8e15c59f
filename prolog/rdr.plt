:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(kb).
:- use_module(rdr).

% The fruit RDR of section 4.3: conditions are Slot=Value tests on a case,
% a list of Slot=Value pairs.
holds(Case, Slot=Value) :- memberchk(Slot=Value, Case).

classify(Case, Fruit) :- rdr_eval(fruit, holds, Case, Fruit, _).

% Train as in 4.3: each new case that is misclassified gets a rule under the
% last rule that fired (an exception), with the conditions the trainer keeps.
train(Case, Correct, Keep) :-
    rdr_eval(fruit, holds, Case, Got, Path),
    (   Got == Correct
    ->  true
    ;   last(Path, Last),
        include([C]>>memberchk(C, Keep), Case, Conds),
        rdr_add(fruit, Last, Conds, Correct, Case, _)
    ).

fruit_rdr :-
    kb_open_memory([]),
    rdr_new(fruit, unknown, default),
    train([colour=yellow, shape=long], banana, [colour=yellow]),
    train([colour=red, shape=round], apple, [colour=red]),
    train([colour=yellow, shape=round], lemon, [shape=round]).

:- begin_tests(rdr, [setup(fruit_rdr), cleanup(kb_close)]).

test(banana, [F == banana]) :- classify([colour=yellow, shape=long], F).
test(lemon_is_an_exception_to_banana, [F == lemon]) :- classify([colour=yellow, shape=round], F).
test(apple_is_an_alternative, [F == apple]) :- classify([colour=red, shape=round], F).
test(apple_any_shape, [F == apple]) :- classify([colour=red, shape=long], F).
test(default_unknown, [F == unknown]) :- classify([colour=green, shape=round], F).

test(structure) :-
    rdr_children(fruit, 1, [B, A]),
    rdr_rule(fruit, B, 1, [colour=yellow], banana),
    rdr_rule(fruit, A, 1, [colour=red], apple),
    rdr_children(fruit, B, [L]),
    rdr_rule(fruit, L, B, [shape=round], lemon).

test(cornerstones_are_stored) :-
    rdr_rule(fruit, L, _, _, lemon),
    rdr_cornerstone(fruit, L, [colour=yellow, shape=round]).

test(path_ends_at_deciding_rule, [Path == [1, 2, 4]]) :-
    rdr_eval(fruit, holds, [colour=yellow, shape=round], _, Path).

test(same_rule_not_added_twice) :-
    rdr_add(fruit, 1, [colour=red], apple, [colour=red, shape=oval], Id),
    rdr_rule(fruit, Id, 1, [colour=red], apple),
    aggregate_all(count, rdr_rule(fruit, _, _, _, _), 4).

test(shown_as_clauses) :-
    rdr_clauses(fruit, Lines),
    atomic_list_concat(Lines, '\n', Text),
    sub_atom(Text, _, _, _, 'fruit(Frame, Case, unknown, 1) :-'),
    sub_atom(Text, _, _, _, 'fruit(Frame, Case, banana, 2) :-'),
    sub_atom(Text, _, _, _, 'exception to r2'),
    sub_atom(Text, _, _, _, 'has(Frame, Case, shape, round)').

% The clauses of rdr_program/2 conclude what rdr_eval/5 concludes, at the
% same rule, for every case (here every case of a small domain).
test(program_agrees_with_evaluation) :-
    program_module(fruit, M),
    forall(domain_case(Case),
           ( rdr_eval(fruit, holds, Case, K, Path), last(Path, R),
             findall(K1-R1, M:fruit(fruit, Case, K1, R1), [K-R]) )).

:- end_tests(rdr).

% Random policies (conditions on three attributes of three values each):
% the compiled clauses hold for exactly one rule, the one rdr_eval/5 ends
% at, for every one of the 27 cases.
:- begin_tests(rdr_program, [setup(kb_open_memory([])), cleanup(kb_close)]).

test(random_policies_agree_with_evaluation) :-
    set_random(seed(7)),
    forall(between(1, 60, N),
           ( atom_concat(random_policy_, N, P),
             random_policy(P),
             program_module(P, M),
             forall(domain_case(Case),
                    ( rdr_eval(P, holds, Case, K, Path), last(Path, R),
                      Goal =.. [P, P, Case, K1, R1],
                      findall(K1-R1, M:Goal, [K-R]) )) )).

:- end_tests(rdr_program).

domain_case([colour=C, shape=S, size=Z]) :-
    member(C, [red, yellow, green]),
    member(S, [long, round, oval]),
    member(Z, [small, medium, large]).

random_policy(P) :-
    rdr_new(P, k0, default),
    random_between(1, 12, NRules),
    forall(between(1, NRules, I),
           ( findall(Id, rdr_rule(P, Id, _, _, _), Ids),
             random_member(Parent, Ids),
             random_between(1, 2, NC),
             findall(A=V, ( between(1, NC, _),
                            random_member(A, [colour, shape, size]),
                            attribute_value(A, V) ), Conds0),
             sort(Conds0, Conds),
             atom_concat(k, I, K),
             rdr_add(P, Parent, Conds, K, case(I), _) )).

attribute_value(colour, V) :- random_member(V, [red, yellow, green]).
attribute_value(shape, V) :- random_member(V, [long, round, oval]).
attribute_value(size, V) :- random_member(V, [small, medium, large]).

% Compile a policy into a module of its own with has/4 as its condition.
program_module(P, M) :-
    atom_concat(rdr_test_, P, M),
    rdr_program(P, Clauses),
    Head =.. [P, _, _, _, _],
    catch(retractall(M:Head), _, true),
    M:assertz((has(_, Case, S, V) :- memberchk(S=V, Case))),
    forall(member(clause(_, _, C), Clauses), assertz(M:C)).
