:- module(cache,
          [ cache_valid/3,              % +Cache, +Generation, :Clear
            cache_add/4                 % +Cache, +Limit, :Clear, :Fact
          ]).
:- use_module(library(error)).

/** <module> Bounded caches kept while a generation stays the same

A cache is a module's dynamic facts holding what was computed from stored
facts, with a name (an atom) and a *generation*: a number that changes
whenever what it was computed from may have (frames_generation/1,
journal_watch_generation/2).  Before a lookup the owner calls
cache_valid/3, which drops the facts (the owner's Clear goal) when the
generation is not the one they were made at; cache_add/4 adds a fact and
starts the cache again when it holds Limit facts, so that a long-running
process never holds more than a bound.

The facts are the owner's: asserted in its module, and, inside a
transaction, undone with it, as is the generation they were made at, so
that a cache always describes the facts it was computed from.

```
memo_valid :- frames_generation(G), cache_valid(my_memo, G, memo_clear).
memo_add(F) :- cache_add(my_memo, 100000, memo_clear, F).
```
*/

:- meta_predicate
    cache_valid(+, +, 0),
    cache_add(+, +, 0, :).

% The generation a cache's facts were made at is a fact too, so that a
% transaction that fails undoes a clear and its new generation together
% (a global variable would keep the new generation over the old facts).
% The count of facts is a global variable: after a rollback it may be
% off by what the transaction added, which only moves the bound.
:- dynamic generation_/2.           % Cache, Generation

%!  cache_valid(+Cache, +Generation, :Clear) is det.
%
%   Cache holds facts made at Generation: if it was made at another one,
%   call Clear (which removes its facts) and note Generation.

cache_valid(Cache, Gen, Clear) :-
    (   generation_(Cache, Gen0), Gen0 == Gen
    ->  true
    ;   must_be(atom, Cache),
        call(Clear),
        retractall(generation_(Cache, _)),
        assertz(generation_(Cache, Gen)),
        nb_setval(Cache, 0)
    ).

%!  cache_add(+Cache, +Limit, :Clear, :Fact) is det.
%
%   Assert Fact in Cache; when Cache already holds Limit facts, Clear it
%   first.

cache_add(Cache, Limit, Clear, Fact) :-
    (   nb_current(Cache, N0) -> true ; N0 = 0 ),
    (   N0 >= Limit
    ->  call(Clear), N = 1
    ;   N is N0 + 1
    ),
    nb_setval(Cache, N),
    assertz(Fact).
