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
    rdr_clauses(fruit, fruit, Lines),
    atomic_list_concat(Lines, '\n', Text),
    sub_atom(Text, _, _, _, 'fruit(Case, unknown).'),
    sub_atom(Text, _, _, _, 'fruit(Case, banana) :-'),
    sub_atom(Text, _, _, _, 'exception to r2'),
    sub_atom(Text, _, _, _, 'has(Case, shape, round)').

:- end_tests(rdr).
