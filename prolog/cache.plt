:- use_module(library(plunit)).
:- use_module(cache).

:- dynamic ct_fact/1.

ct_clear :- retractall(ct_fact(_)).

ct_facts(Fs) :- findall(X, ct_fact(X), Fs).

% the facts are asserted in the module that calls cache_add/4: this file's
ct_add(Limit, X) :- cache_add(ct_cache, Limit, ct_clear, ct_fact(X)).

ct_fresh :- ct_clear, cache_valid(ct_cache, none, ct_clear).

:- begin_tests(cache, [cleanup(ct_clear)]).

test(kept_while_generation_stays, [setup(ct_fresh), Fs == [a, b]]) :-
    cache_valid(ct_cache, 1, ct_clear),
    ct_add(10, a),
    cache_valid(ct_cache, 1, ct_clear),
    ct_add(10, b),
    cache_valid(ct_cache, 1, ct_clear),
    ct_facts(Fs).

test(cleared_when_generation_changes, [setup(ct_fresh), Fs == [b]]) :-
    cache_valid(ct_cache, 1, ct_clear),
    ct_add(10, a),
    cache_valid(ct_cache, 2, ct_clear),
    ct_add(10, b),
    ct_facts(Fs).

test(starts_again_at_the_limit, [setup(ct_fresh), Fs == [c]]) :-
    cache_valid(ct_cache, 1, ct_clear),
    ct_add(2, a),
    ct_add(2, b),
    ct_add(2, c),
    ct_facts(Fs).

% a clear undone by a failed transaction takes its generation with it
test(rolled_back_clear_keeps_the_old_generation, [setup(ct_fresh), Fs == [a, b]]) :-
    cache_valid(ct_cache, 1, ct_clear),
    ct_add(10, a),
    catch(transaction(( cache_valid(ct_cache, 2, ct_clear), throw(undo) )), undo, true),
    cache_valid(ct_cache, 1, ct_clear),     % the facts are those of 1: kept
    ct_add(10, b),
    ct_facts(Fs).

test(cache_name_must_be_an_atom, [error(type_error(atom, "c"))]) :-
    cache_valid("c", 1, true).

:- end_tests(cache).
