:- module(rdr,
          [ rdr_new/3,                  % +Policy, +Conclusion, +Comment
            rdr_exists/1,               % ?Policy
            rdr_add/6,                  % +Policy, +Parent, +Conditions, +Conclusion, +Cornerstone, -Id
            rdr_add/7,                  % +Policy, +Parent, +Conditions, +Conclusion, +Cornerstone, +Key, -Id
            rdr_add_cornerstone/4,      % +Policy, +Id, +Cornerstone, +Key
            rdr_forget_case/1,          % +Case
            rdr_rule/5,                 % ?Policy, ?Id, ?Parent, ?Conditions, ?Conclusion
            rdr_children/3,             % +Policy, +Id, -Children
            rdr_root/2,                 % +Policy, -Id
            rdr_eval/5,                 % +Policy, :Holds, +Case, -Conclusion, -Path
            rdr_cornerstone/3,          % ?Policy, ?Id, ?Case
            rdr_copy/2,                 % +From, +To
            rdr_delete/1,               % +Policy
            rdr_remove/2,               % +Policy, +Id
            rdr_program/2,              % +Policy, -Clauses
            rdr_clauses/2,              % +Policy, -Lines
            rdr_generation/2,           % +Policy, -Generation
            rdr_path/3,                 % +Policy, +Rule, -Path
            rdr_policies/1              % -Policies
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(journal).

/** <module> Ripple-Down Rules as Prolog clauses

A policy is a tree of rules, each `if Conditions then Conclusion`.  The
root has no conditions (`if true then ...`, the default).  The children of
a rule are its *exceptions*, tried in the order they were added; among
them they are *alternatives* (`except if ... else if ...`).  A case is
evaluated from the root: while some child of the current rule has all its
conditions hold, descend into the first such child; the conclusion is that
of the last rule reached (the corrected evaluation of algorithms 25 and
35).  Every rule added for a case stores that case as its *cornerstone*.

Conditions are terms interpreted by the caller: rdr_eval/5 takes a closure
`Holds` called as call(Holds, Case, Condition).

```
?- rdr_new(fruit, unknown, default),
   rdr_root(fruit, R),
   rdr_add(fruit, R, [colour=yellow], banana, banana_1, _).
```
*/

:- meta_predicate
    rdr_eval(+, 3, +, -, -).

:- dynamic
    rule_/5,                        % Policy, Id, Parent, Conditions, Conclusion
    cornerstone_/3,                 % Policy, Id, Case
    case_key_/4,                    % Digest, Policy, Id, Case: a cornerstone's key
    comment_/3.                     % Policy, Id, Comment

:- dynamic generation_/2.           % Policy, N: not kept on disk

:- journal_persistent([rdr:rule_/5, rdr:cornerstone_/3, rdr:case_key_/4, rdr:comment_/3]).

%!  rdr_new(+Policy, +Conclusion, +Comment) is det.
%
%   Create Policy with only its default rule, `if true then Conclusion`.
%
%   @error permission_error(create, policy, Policy) if it exists.

rdr_new(Policy, Conclusion, Comment) :-
    must_be(ground, Policy),
    must_be(ground, Conclusion),
    (   rule_(Policy, _, _, _, _)
    ->  permission_error(create, policy, Policy)
    ;   journal_transaction(
            ( journal_assert(rdr:rule_(Policy, 1, none, [], Conclusion)),
              journal_assert(rdr:comment_(Policy, 1, Comment))
            )),
        changed(Policy)
    ).

%!  rdr_exists(?Policy) is nondet.
%
%   Policy has rules of its own.

rdr_exists(Policy) :-
    rule_(Policy, 1, none, _, _).

%!  rdr_policies(-Policies) is det.
%
%   All policies, sorted.

rdr_policies(Ps) :-
    findall(P, rule_(P, 1, none, _, _), Ps0),
    sort(Ps0, Ps).

%!  rdr_root(+Policy, -Id) is det.
%
%   Id of the default rule of Policy.

rdr_root(Policy, 1) :-
    (   rule_(Policy, 1, none, _, _)
    ->  true
    ;   existence_error(policy, Policy)
    ).

%!  rdr_rule(?Policy, ?Id, ?Parent, ?Conditions, ?Conclusion) is nondet.
%
%   A rule of a policy.

rdr_rule(P, Id, Parent, Conds, Concl) :-
    (   ground(P), integer(Id)              % a rule's id is unique in its policy
    ->  rule_(P, Id, Parent0, Conds0, Concl0), !,
        Parent = Parent0, Conds = Conds0, Concl = Concl0
    ;   rule_(P, Id, Parent, Conds, Concl)
    ).

%!  rdr_children(+Policy, +Id, -Children) is det.
%
%   The exceptions of rule Id, in the order they are tried.

rdr_children(P, Id, Children) :-
    findall(C, rule_(P, C, Id, _, _), Children0),
    msort(Children0, Children).

%!  rdr_add(+Policy, +Parent, +Conditions, +Conclusion, +Cornerstone, -Id) is det.
%
%   Add `if Conditions then Conclusion` as the last exception of rule
%   Parent, with Cornerstone as its cornerstone case.  An identical rule
%   under the same parent is not added twice: Id is then the existing one
%   and Cornerstone is added to it.  As rdr_add/7 with the case as its own
%   key.

rdr_add(P, Parent, Conds, Concl, Case, Id) :-
    rdr_add(P, Parent, Conds, Concl, Case, Case, Id).

%!  rdr_add(+Policy, +Parent, +Conditions, +Conclusion, +Cornerstone, +Key, -Id) is det.
%
%   As rdr_add/6, where Key (a ground term) says which cornerstones are the
%   same case: a rule keeps one cornerstone per key (rdr_add_cornerstone/4).

rdr_add(P, Parent, Conds, Concl, Case, Key, Id) :-
    must_be(list, Conds),
    must_be(ground, Conds),
    must_be(ground, Concl),
    (   rule_(P, Parent, _, _, _)
    ->  true
    ;   existence_error(rule, P:Parent)
    ),
    msort(Conds, Sorted),
    (   rule_(P, Id0, Parent, Sorted, Concl)
    ->  Id = Id0,
        rdr_add_cornerstone(P, Id, Case, Key)
    ;   aggregate_all(max(I), rule_(P, I, _, _, _), Max),
        Id is Max + 1,
        journal_transaction(
            ( journal_assert(rdr:rule_(P, Id, Parent, Sorted, Concl)),
              add_case(P, Id, Case, Key)
            )),
        changed(P)
    ).

%!  rdr_add_cornerstone(+Policy, +Id, +Cornerstone, +Key) is det.
%
%   Make Cornerstone a cornerstone case of rule Id, unless the rule has
%   one with the same Key (a ground term; found through an index, not a
%   scan of the rule's cases).

rdr_add_cornerstone(P, Id, Case, Key) :-
    must_be(ground, Key),
    variant_sha1(Key, Digest),
    (   case_key_(Digest, P, Id, _)
    ->  true
    ;   cornerstone_(P, Id, Case)
    ->  true
    ;   journal_transaction(add_case(P, Id, Case, Key))
    ).

add_case(P, Id, Case, Key) :-
    variant_sha1(Key, Digest),
    journal_assert(rdr:cornerstone_(P, Id, Case)),
    journal_assert(rdr:case_key_(Digest, P, Id, Case)).

%!  rdr_forget_case(+Case) is det.
%
%   Remove Case from the cornerstones of every rule (the rules stay).

rdr_forget_case(Case) :-
    journal_transaction(
        ( forall(cornerstone_(P, Id, Case), journal_retract(rdr:cornerstone_(P, Id, Case))),
          forall(case_key_(D, P, Id, Case), journal_retract(rdr:case_key_(D, P, Id, Case))) )).

%!  rdr_cornerstone(?Policy, ?Id, ?Case) is nondet.
%
%   Case is a cornerstone of rule Id of Policy.

rdr_cornerstone(P, Id, Case) :-
    cornerstone_(P, Id, Case).

%!  rdr_copy(+From, +To) is det.
%
%   Give policy To the rules of From (with their cornerstones); used when
%   a frame that inherited a policy gets one of its own.

rdr_copy(From, To) :-
    (   rule_(To, _, _, _, _)
    ->  permission_error(create, policy, To)
    ;   true
    ),
    journal_transaction(
        ( forall(rule_(From, I, Pa, C, K), journal_assert(rdr:rule_(To, I, Pa, C, K))),
          forall(cornerstone_(From, I, Case), journal_assert(rdr:cornerstone_(To, I, Case))),
          forall(case_key_(D, From, I, Case), journal_assert(rdr:case_key_(D, To, I, Case))),
          forall(comment_(From, I, M), journal_assert(rdr:comment_(To, I, M)))
        )),
    changed(To).

%!  rdr_delete(+Policy) is det.
%
%   Remove a policy and its cornerstones.

rdr_delete(P) :-
    journal_transaction(
        ( forall(rule_(P, I, Pa, C, K), journal_retract(rdr:rule_(P, I, Pa, C, K))),
          forall(cornerstone_(P, I, Case), journal_retract(rdr:cornerstone_(P, I, Case))),
          forall(case_key_(D, P, I, Case), journal_retract(rdr:case_key_(D, P, I, Case))),
          forall(comment_(P, I, M), journal_retract(rdr:comment_(P, I, M)))
        )),
    changed(P).

%!  rdr_remove(+Policy, +Id) is det.
%
%   Remove rule Id, which must have no exceptions, with its cornerstones.
%
%   @error permission_error(remove, rule, Id) for the root or a rule with
%   exceptions.

rdr_remove(P, Id) :-
    (   rule_(P, Id, Parent, Conds, Concl), Parent \== none, \+ rule_(P, _, Id, _, _)
    ->  journal_transaction(
            ( journal_retract(rdr:rule_(P, Id, Parent, Conds, Concl)),
              forall(cornerstone_(P, Id, C), journal_retract(rdr:cornerstone_(P, Id, C))),
              forall(case_key_(D, P, Id, C), journal_retract(rdr:case_key_(D, P, Id, C))),
              forall(comment_(P, Id, M), journal_retract(rdr:comment_(P, Id, M)))
            )),
        changed(P)
    ;   permission_error(remove, rule, P:Id)
    ).

%!  rdr_path(+Policy, +Rule, -Path) is det.
%
%   Path lists the rules from the root down to Rule.

rdr_path(P, Id, Path) :-
    rdr_path_(P, Id, [], Path).

rdr_path_(P, Id, Acc, Path) :-
    (   rule_(P, Id, Parent, _, _)
    ->  (   Parent == none
        ->  Path = [Id|Acc]
        ;   rdr_path_(P, Parent, [Id|Acc], Path)
        )
    ;   existence_error(rule, P:Id)
    ).

%!  rdr_eval(+Policy, :Holds, +Case, -Conclusion, -Path) is det.
%
%   Conclusion is what Policy concludes for Case; Path lists the rules
%   reached from the root, the deciding rule last.

rdr_eval(P, Holds, Case, Concl, Path) :-
    rdr_root(P, Root),
    descend(P, Root, Holds, Case, Path),
    last(Path, Last),
    once(rule_(P, Last, _, _, Concl)).

descend(P, Id, Holds, Case, [Id|Path]) :-
    rdr_children(P, Id, Children),
    (   member(C, Children),
        rule_(P, C, Id, Conds, _),
        forall(member(Cond, Conds), call(Holds, Case, Cond))
    ->  descend(P, C, Holds, Case, Path)
    ;   Path = []
    ).

%!  rdr_program(+Policy, -Clauses) is det.
%
%   Policy compiled into Prolog clauses, one for each rule, root first,
%   each with its rule's comment (clause(Id, Comment, Clause)).  Rule Id
%   `if C1, ..., Cn then K` becomes
%
%       Policy(Subject, Case, K, Id) :- Reached, G1, ..., Gn, \+ E1, ..., \+ Em.
%
%   where Gi is condition Ci called with the subject and the case as its
%   first arguments (match(S) becomes match(Subject, Case, S), Slot=Value
%   becomes has(Subject, Case, Slot, Value)), Reached
%   says that the case reached the rule's parent and no earlier
%   alternative under it, and Ej are the conditions of each exception of
%   the rule: the exception chain made explicit, so that for any case
%   exactly one clause holds, the one of the rule rdr_eval/5 ends at.

rdr_program(P, Clauses) :-
    rdr_root(P, Root),
    findall(clause(Id, Comment, Clause),
            ( rule_path(P, Root, [], Id, Guards),
              rule_clause(P, Id, Guards, Clause),
              rule_comment(P, Id, Comment) ),
            Clauses).

% rule_path(+P, +Id, +Guards0, -Rule, -Guards): Rule is Id or below it,
% depth first in the order of evaluation; Guards the goals that say a case
% reaches Rule (as Subject-Case-Goal closures over fresh variables).
rule_path(_, Id, Guards, Id, Guards).
rule_path(P, Id, Guards0, Rule, Guards) :-
    rdr_children(P, Id, Children),
    append(Before, [C|_], Children),
    rule_(P, C, _, Conds, _),
    findall(not(Cs), ( member(B, Before), rule_(P, B, _, Cs, _) ), Nots),
    append(Guards0, Nots, G1),
    append(G1, [all(Conds)], G2),
    rule_path(P, C, G2, Rule, Guards).

rule_clause(P, Id, Guards, (Head :- Body)) :-
    rule_(P, Id, _, _, Concl),
    Head =.. [P, Subject, Case, Concl, Id],
    rdr_children(P, Id, Children),
    findall(not(Cs), ( member(C, Children), rule_(P, C, _, Cs, _) ), ExcNots),
    append(Guards, ExcNots, All),
    foldl(guard_goals(Subject, Case), All, Goals, []),
    list_conj(Goals, Body).

guard_goals(S, C, all(Conds)) -->
    { maplist(cond_goal(S, C), Conds, Gs0), exclude(==(true), Gs0, Gs) },
    Gs.
guard_goals(S, C, not(Conds)) -->
    { maplist(cond_goal(S, C), Conds, Gs0), exclude(==(true), Gs0, Gs) },
    (   { Gs == [] } -> [fail]
    ;   { list_conj(Gs, G) }, [\+ G]
    ).

cond_goal(_, _, true, true) :- !.
cond_goal(S, C, Slot=Value, has(S, C, Slot, Value)) :- !.
cond_goal(S, C, Cond, Goal) :-
    (   compound(Cond)
    ->  compound_name_arguments(Cond, N, Args),
        Goal =.. [N, S, C|Args]
    ;   Goal =.. [Cond, S, C]
    ).

list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, Rest)) :-
    list_conj(Gs, Rest).

rule_comment(P, Id, Text) :-
    rule_(P, Id, Parent, _, _),
    findall(C, cornerstone_(P, Id, C), Cs),
    (   Parent == none
    ->  format(atom(Text), 'r~w: the default rule', [Id])
    ;   Cs == []
    ->  format(atom(Text), 'r~w: exception to r~w', [Id, Parent])
    ;   length(Cs, N), Cs = [C1|_],
        (   N =:= 1
        ->  format(atom(Text), 'r~w: exception to r~w; cornerstone ~q', [Id, Parent, C1])
        ;   N1 is N - 1,
            format(atom(Text), 'r~w: exception to r~w; cornerstones ~q and ~d more',
                   [Id, Parent, C1, N1])
        )
    ).

%!  rdr_clauses(+Policy, -Lines) is det.
%
%   Lines are the clauses of rdr_program/2 as Prolog text, each after a
%   comment line with its rule, indented by its depth in the tree: text
%   that, consulted with the condition predicates defined, runs the
%   policy.

rdr_clauses(P, Lines) :-
    rdr_program(P, Clauses),
    findall(L, ( member(clause(Id, Comment, Clause), Clauses),
                 rule_depth(P, Id, D),
                 clause_lines(D, Comment, Clause, Ls),
                 member(L, Ls) ), Lines).

rule_depth(P, Id, D) :-
    rule_(P, Id, Parent, _, _),
    (   Parent == none -> D = 0 ; rule_depth(P, Parent, D0), D is D0 + 1 ).

clause_lines(D, Comment, Clause, [CommentLine|Lines]) :-
    N is D * 4,
    length(Cs, N), maplist(=(0' ), Cs), atom_codes(Ind, Cs),
    format(atom(CommentLine), '~w% ~w', [Ind, Comment]),
    Clause = (Head :- _),
    arg(1, Head, Subject), arg(2, Head, Case),
    with_output_to(string(S),
                   portray_clause(current_output, Clause,
                                  [variable_names(['Frame'=Subject, 'Case'=Case])])),
    split_string(S, "\n", "", Parts0),
    exclude(==(""), Parts0, Parts),
    maplist(atom_concat(Ind), Parts, Lines).

%!  rdr_generation(+Policy, -Generation) is det.
%
%   A number that changes whenever Policy's rules change (not its
%   cornerstones): compiled copies of a policy are valid while it stays
%   the same.  Not kept on disk.

rdr_generation(P, G) :-
    (   generation_(P, G0) -> G = G0 ; G = 0 ).

changed(P) :-
    (   retract(generation_(P, G0)) -> true ; G0 = 0 ),
    G is G0 + 1,
    assertz(generation_(P, G)).
