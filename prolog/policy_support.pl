:- module(policy_support,
          [ match/3,                    % +Frame, +Case, +Slot
            mismatch/3,                 % +Frame, +Case, +Slot
            differs/3,                  % +Frame, +Case, +Path
            another/3                   % +Frame, +Case, +Path
          ]).
:- use_module(matching, [condition_holds/3]).

/** <module> The conditions of recall policies run as clauses

The support module of the clauses that `episodic rules show` prints and
the engine runs (policies.pl): with it, and a memory open, the printed
clauses load into a plain `swipl` and conclude what the engine concludes.

```
$ swipl prolog/policy_support.pl
?- use_module(library(kb)), kb_open('memory/', []),
   rules:consult('rules.pl'),
   rules:jack_visits(jack_visits, event_7, Conclusion, Rule).
```

  - match(Frame, Case, Slot): the slot's values match (algorithm 30);
  - mismatch(Frame, Case, Slot): they do not;
  - differs(Frame, Case, Path): the case has none of the frame's values
    at the leaf path Path;
  - another(Frame, Case, Path): it has values there, and none of the
    frame's.

Each is the condition of matching.pl (condition_holds/3), where their
meaning is documented.
*/

%!  match(+Frame, +Case, +Slot) is semidet.
%
%   The values of Slot match (matching:condition_holds/3, match(Slot)).

match(F, C, S) :-
    condition_holds(F, C, match(S)).

%!  mismatch(+Frame, +Case, +Slot) is semidet.
%
%   The values of Slot do not match.

mismatch(F, C, S) :-
    condition_holds(F, C, mismatch(S)).

%!  differs(+Frame, +Case, +Path) is semidet.
%
%   Case has none of Frame's values at Path.

differs(F, C, P) :-
    condition_holds(F, C, differs(P)).

%!  another(+Frame, +Case, +Path) is semidet.
%
%   Case has values at Path, and none of Frame's.

another(F, C, P) :-
    condition_holds(F, C, another(P)).
