:- module(explain,
          [ memory_explain/2            % +Recall, -Lines
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(frames).
:- use_module(rdr).
:- use_module(matching).
:- use_module(recall).

/** <module> Why a recall came out as it did

memory_explain/2 takes a recall made by memory_recall/2, which carries its
event, and explains that recall: whatever was recalled since, the values
shown are those of its own event.
*/

%!  memory_explain(+Recall, -Lines) is det.
%
%   Why Recall came out as it did: for the recalled type, the chain of
%   rules that fired and, for each condition of the deciding rule, the
%   values that matched (one level into nested frames).

memory_explain(Recall, Lines) :-
    (   recall_parts(Recall, E, Type, Candidates, Matches, Coll)
    ->  true
    ;   type_error(recall, Recall)
    ),
    explain(E, Type, Candidates, Matches, Coll, Lines).

explain(_, none, Candidates, _, _, [Line]) :-
    !,
    (   Candidates == []
    ->  Line = 'no type shares an effect with this event: a new type'
    ;   format(atom(Line), 'candidates ~q share an effect, but no policy concluded match', [Candidates])
    ).
explain(E, Type, _, Matches, Coll, [Head|Lines]) :-
    memberchk(Type-Path, Matches),
    event_type(Type, G, _),
    policy_of(G, P),
    format(atom(Head), '~q recalled from the ~w collection by the policy of ~q',
           [Type, Coll, P]),
    explain_policy(G, P, E, Path, '  ', Lines).

% The rules reached, root first, then for the deciding rule each condition
% with the values it compared; frame-valued slots one level down.
explain_policy(G, P, E, Path, Ind, Lines) :-
    findall(L, ( member(Id, Path), rdr_rule(P, Id, _, Conds, K),
                 rule_text(Id, Conds, K, T), atom_concat(Ind, T, L) ), RuleLines),
    last(Path, Last),
    rdr_rule(P, Last, _, Conds, _),
    findall(L, ( member(C, Conds), condition_lines(G, E, C, Ind, Ls), member(L, Ls) ), CondLines),
    append(RuleLines, CondLines, Lines).

rule_text(Id, [], K, T) :- !,
    format(atom(T), 'r~w: if true then ~q', [Id, K]).
rule_text(Id, Conds, K, T) :-
    format(atom(T), 'r~w: if ~q then ~q', [Id, Conds, K]).

condition_lines(G, E, match(S), Ind, [L|Sub]) :- !,
    slot_values(G, S, Vs),
    (   Vs = [V], is_frame(V), frame_kind(V, generic)
    ->  format(atom(L), '~w  ~w: the ~q frame matched by its own policy', [Ind, S, V]),
        (   slot_values(E, S, [IV]), is_frame(IV),
            frames_match(V, IV, match, SubPath)
        ->  policy_of(V, SP), atom_concat(Ind, '    ', Ind2),
            findall(X, ( last(SubPath, SL), rdr_rule(SP, SL, _, SC, _),
                         member(match(SS), SC), slot_values(V, SS, SVs),
                         slot_values(IV, SS, IVs),
                         maplist(value_text, SVs, Ts),
                         maplist(value_text, IVs, ITs),
                         atomic_list_concat(Ts, ', ', TT),
                         atomic_list_concat(ITs, ', ', ITT),
                         format(atom(X), '~w~w: ~w (this event: ~w)', [Ind2, SS, TT, ITT]) ),
                    Sub)
        ;   Sub = []
        )
    ;   format(atom(L), '~w  ~w matched ~q', [Ind, S, Vs]), Sub = []
    ).
condition_lines(G, E, another(Path), Ind, Lines) :- !,
    condition_lines(G, E, differs(Path), Ind, Lines).
condition_lines(G, E, differs(Path), Ind, [L]) :- !,
    path_values(G, Path, GVs),
    path_values(E, Path, EVs),
    format(atom(L), '~w  ~w: ~q here, ~q in the type', [Ind, Path, EVs, GVs]).
condition_lines(_, _, C, Ind, [L]) :-
    format(atom(L), '~w  ~q held', [Ind, C]).

% A value as a person reads it: a predicate frame as a literal, an object
% by its name or class.
value_text(V, T) :-
    (   is_frame(V), slot_values(V, name, [N]), slot_values(V, arity, [_])
    ->  slot_values(V, arguments, As0),
        ( As0 = [As] -> true ; As = [] ),
        maplist(arg_text, As, ATs),
        ( ATs == [] -> Lit = N ; atomic_list_concat(ATs, ', ', AT), format(atom(Lit), '~w(~w)', [N, AT]) ),
        ( slot_values(V, negated, [true]) -> format(atom(T), 'not ~w', [Lit]) ; T = Lit )
    ;   format(atom(T), '~q', [V])
    ).

arg_text(A, T) :-
    (   is_frame(A), slot_values(A, name, [N]) -> T = N
    ;   is_frame(A), slot_values(A, class, [C]) -> format(atom(T), 'a ~w', [C])
    ;   is_frame(A) -> T = 'anything'
    ;   format(atom(T), '~q', [A])
    ).
