:- module(policies,
          [ policy_call/5,              % +Policy, +Frame, +Case, -Conclusion, -Rule
            policy_module/2,            % +Policy, -Module
            policies_compile_all/0,
            policies_reset/0
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(rdr).
:- use_module(policy_support).
:- use_module(journal, [journal_watch/2, journal_watch_generation/2]).

/** <module> Recall policies run as Prolog clauses

Each recall policy (an RDR of rdr.pl) is compiled by rdr_program/2 into
clauses of its own module, `policy:Name`, one clause a rule:

```
jack_visits(Frame, Case, match, 2) :-
    match(Frame, Case, action),
    \+ differs(Frame, Case, action/effects/at_house(1)/name).
```

Frame is the generic frame the policy is used for (a frame without a
policy of its own uses its ancestor's), Case the instance it is matched
with.  The conditions are the predicates of policy_support.pl.  A policy is
compiled when it is first called and again after its rules change
(rdr_generation/2); what `episodic rules show` prints is exactly these
clauses.
*/

:- dynamic compiled_/2.             % Policy, Generation
:- dynamic compiled_all_/1.         % Generation of policies_changes when all were compiled

:- initialization(journal_watch(policies_changes, [rdr:rule_/5])).

%!  policy_module(+Policy, -Module) is det.
%
%   The module that holds Policy's clauses.

policy_module(P, M) :-
    must_be(atom, P),
    atom_concat('policy:', P, M).

%!  policy_call(+Policy, +Frame, +Case, -Conclusion, -Rule) is det.
%
%   Run Policy's clauses for Frame and Case: Conclusion of the rule Rule
%   the case ends at.

policy_call(P, F, C, K, R) :-
    ensure_compiled(P, M),
    (   call(M:P, F, C, K0, R0)
    ->  K = K0, R = R0
    ;   domain_error(exhaustive_policy, P)      % cannot happen: one clause holds
    ).

ensure_compiled(P, M) :-
    policy_module(P, M),
    rdr_generation(P, G),
    (   compiled_(P, G)
    ->  true
    ;   compile(P, M, G)
    ).

compile(P, M, G) :-
    rdr_program(P, Clauses),
    Head =.. [P, _, _, _, _],
    (   current_predicate(M:P/4)
    ->  retractall(M:Head)
    ;   dynamic(M:P/4),
        add_import_module(M, policy_support, start)
    ),
    forall(member(clause(_, _, Clause), Clauses), assertz(M:Clause)),
    retractall(compiled_(P, _)),
    assertz(compiled_(P, G)).

%!  policies_compile_all is det.
%
%   Compile every policy that is not compiled at its current rules.
%   Cheap when no rule changed since it last ran.  A caller that is about
%   to recall inside a snapshot that is undone (journal_hypothetical/1)
%   runs it first, so that the policies compiled are not undone with it.

policies_compile_all :-
    journal_watch_generation(policies_changes, G),
    (   compiled_all_(G)
    ->  true
    ;   forall(( rdr_exists(P), atom(P) ), ensure_compiled(P, _)),
        retractall(compiled_all_(_)),
        assertz(compiled_all_(G))
    ).

%!  policies_reset is det.
%
%   Forget every compiled policy (they are compiled again when called).

policies_reset :-
    retractall(compiled_all_(_)),
    forall(retract(compiled_(P, _)),
           ( policy_module(P, M),
             Head =.. [P, _, _, _, _],
             retractall(M:Head) )).
