:- use_module(library(plunit)).
:- use_module(cache).

:- dynamic ct_fact/3.                   % Key, Generation, Value

ct_clear :- retractall(ct_fact(_, _, _)), nb_setval(ct_cache, 0).

% the facts are asserted in the module that calls cache_add/4: this file's
ct_add(Limit, Gen, X) :-
    cache_key(Gen, x, K),
    cache_add(ct_cache, Limit, ct_clear, ct_fact(K, Gen, X)).

ct_seen(Gen, Xs) :-
    cache_key(Gen, x, K),
    findall(X, ct_fact(K, Gen, X), Xs).

:- begin_tests(cache, [setup(ct_clear), cleanup(ct_clear)]).

test(seen_while_the_generation_stays, [setup(ct_clear), Xs == [a, b]]) :-
    ct_add(10, 1, a),
    ct_add(10, 1, b),
    ct_seen(1, Xs).

test(a_new_generation_sees_none_and_retracts_none, [setup(ct_clear), [New, All] == [[b], 2]]) :-
    ct_add(10, 1, a),
    ct_add(10, 2, b),
    ct_seen(2, New),
    aggregate_all(count, ct_fact(_, _, _), All).

test(starts_again_at_the_limit, [setup(ct_clear), Xs == [c]]) :-
    ct_add(2, 1, a),
    ct_add(2, 1, b),
    ct_add(2, 1, c),
    ct_seen(1, Xs).

% what a failed transaction added is gone with it; what was there stays
test(a_failed_transaction_takes_its_facts, [setup(ct_clear), [Old, New] == [[a], []]]) :-
    ct_add(10, 1, a),
    catch(transaction(( ct_add(10, 2, b), throw(undo) )), undo, true),
    ct_seen(1, Old),
    ct_seen(2, New).

test(keys_are_equal_for_equal_arguments, [true(K1 == K2)]) :-
    cache_key(7, f(a, [b]), K1),
    cache_key(7, f(a, [b]), K2).

test(cache_name_must_be_an_atom, [error(type_error(atom, "c"))]) :-
    cache_add("c", 10, true, ct_fact(0, 0, none)).

:- end_tests(cache).
