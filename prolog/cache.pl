:- module(cache,
          [ cache_key/3,                % +Generation, +About, -Key
            cache_add/4                 % +Cache, +Limit, :Clear, :Fact
          ]).
:- use_module(library(error)).

/** <module> Bounded caches whose facts hold the generation they were made at

A cache is a module's dynamic facts holding what was computed from stored
facts, with a name (an atom).  Each fact holds the *generation* it was
computed at, a number that changes whenever what it was computed from
may have (frames_generation/1, journal_watch_generation/2), and as its
first argument a key hashed from that generation and what the fact is
about (cache_key/3).  A lookup computes the key of the current
generation, so it finds only facts of that generation: a change makes
every older fact unseen without retracting any.  cache_add/4 adds a fact
and starts the cache again (the owner's Clear goal retracts them all)
when it holds Limit facts, so that a long-running process never holds
more than a bound.

Why not retract on a change: inside a transaction a retracted clause
stays in its predicate until the transaction ends (it comes back if the
transaction fails), and every later scan of the predicate passes it; a
training step is one transaction that changes frames a few dozen times,
and clearing the caches at each change made each clear scan all the
facts retracted before it in that step (a third of a training step's
time on the household benchmark).

Why this is safe: the facts are asserted in the owner's module and,
inside a transaction, undone with it.  The generations are global
variables: a transaction that fails leaves them counted up, so no fact
of a generation it made is left; journal_hypothetical/1 puts them back
as they were, and undoes every fact made inside it with them.  So a
fact of the current generation was made from the facts as they are.

```
lookup(F, V) :- frames_generation(G), cache_key(G, F, K), my_cache_(K, G, F, V).
remember(F, V) :- frames_generation(G), cache_key(G, F, K),
    cache_add(my_cache, 100000, my_clear, my_cache_(K, G, F, V)).
```
*/

:- meta_predicate
    cache_add(+, +, 0, :).

%!  cache_key(+Generation, +About, -Key) is det.
%
%   Key is the first argument of a cache fact about About (a ground term)
%   made at Generation: an integer, equal for equal arguments.  Facts
%   with one key may still differ in what they are about (a hash
%   collision): a lookup matches Generation and About too.

cache_key(Gen, About, Key) :-
    term_hash(Gen-About, Key).

%!  cache_add(+Cache, +Limit, :Clear, :Fact) is det.
%
%   Assert Fact in Cache; when Cache already holds Limit facts, Clear it
%   first.  The count of facts is a global variable: after a rollback it
%   may be off by what the transaction added, which only moves the bound.
%
%   @error type_error(atom, Cache) if Cache is not an atom.

cache_add(Cache, Limit, Clear, Fact) :-
    (   nb_current(Cache, N0) -> true ; must_be(atom, Cache), N0 = 0 ),
    (   N0 >= Limit
    ->  call(Clear), N = 1
    ;   N is N0 + 1
    ),
    nb_setval(Cache, N),
    assertz(Fact).
