:- module(recall,
          [ memory_recall/2,            % +Event, -Recall
            recall_parts/6,             % +Recall, -Event, -Type, -Candidates, -Matches, -Collection
            event_type/3,               % ?Type, ?Generic, ?Count
            event_type_add/2,           % +Type, +Generic
            event_type_seen/1,          % +Type
            event_type_index/1,         % +Type
            event_type_remove/1,        % +Type
            event_types_reindex/0,
            type_likeness/3             % +Type, +Event, -Shared
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(journal).
:- use_module(frames).
:- use_module(rdr).
:- use_module(world).
:- use_module(matching).

/** <module> Event types and two-phase recall (algorithm 27)

An event type is a generic frame with a recall policy, and a count of the
labelled occurrences that made it.  Recall is two-phase: a shallow indexed
query finds the types that share an effect with the event (by predicate
name, arity, sign and the classes of the first two arguments), then their
policies are evaluated, the semantic collection (types seen more than
once) first, then the episodic one.

When several types match (the thesis leaves handleManyValidMatches open),
the one recalled is, in this order:

  1. the type most like the event: the most leaves of its generic frame
     (names, classes, times, places, as listed by leaf_paths/3) that the
     event shares (type_likeness/3), so that of two friends of one class
     the one who came is recalled;
  2. the type whose deciding rule has the most conditions (the most
     specific);
  3. the type seen most often;
  4. the type made first.

Every wrong match is specialised when the label comes (episodic.pl).
*/

:- dynamic
    type_/4,                        % Type, Generic, Count, Seq
    index_/2.                       % Key, Type

:- journal_persistent([recall:type_/4, recall:index_/2]).

%!  event_type(?Type, ?Generic, ?Count) is nondet.
%
%   Type's generic frame and how many labelled occurrences made it.

event_type(T, G, N) :-
    type_(T, G, N, _).

%!  event_type_add(+Type, +Generic) is det.
%
%   Record a new type made from its first occurrence, and index it.

event_type_add(T, G) :-
    must_be(atom, T),
    (   type_(T, _, _, _)
    ->  permission_error(create, event_type, T)
    ;   true
    ),
    (   aggregate_all(max(S), type_(_, _, _, S), Max) -> Seq is Max + 1 ; Seq = 1 ),
    journal_transaction(
        ( journal_assert(recall:type_(T, G, 1, Seq)),
          event_type_index(T) )).

%!  event_type_seen(+Type) is det.
%
%   Count one more labelled occurrence of Type.

event_type_seen(T) :-
    (   type_(T, G, N, Seq)
    ->  N1 is N + 1,
        journal_transaction(
            ( journal_retract(recall:type_(T, G, N, Seq)),
              journal_assert(recall:type_(T, G, N1, Seq)) ))
    ;   existence_error(event_type, T)
    ).

%!  event_type_index(+Type) is det.
%
%   Index Type under the keys of its generic frame's effects, replacing
%   what it was indexed under.

event_type_index(T) :-
    type_(T, G, _, _),
    event_keys(G, Keys),
    findall(K, index_(K, T), Old0), sort(Old0, Old),
    (   Old == Keys
    ->  true
    ;   journal_transaction(
            ( forall(member(K, Old), journal_retract(recall:index_(K, T))),
              forall(member(K, Keys), journal_assert(recall:index_(K, T))) ))
    ).

%!  event_type_remove(+Type) is det.
%
%   Forget Type's record and index entries (its frames are the caller's).

event_type_remove(T) :-
    journal_transaction(
        ( forall(type_(T, G, N, S), journal_retract(recall:type_(T, G, N, S))),
          forall(index_(K, T), journal_retract(recall:index_(K, T))) )).

%!  event_types_reindex is det.
%
%   Index again every type that has an index entry of another form than
%   event_keys/2 makes (a memory written by an earlier version, whose
%   keys named the first argument's class only), in one transaction.
%   Nothing is written when every entry is current.

event_types_reindex :-
    findall(T, ( index_(K, T), \+ K = key(_, _, _, _, _) ), Ts0),
    sort(Ts0, Ts),
    (   Ts == []
    ->  true
    ;   journal_transaction(forall(member(T, Ts), event_type_index(T)))
    ).

		 /*******************************
		 *            RECALL            *
		 *******************************/

%!  memory_recall(+Event, -Recall) is det.
%
%   Recall = recall(Event, Type, Candidates, Matches, Collection): Type is
%   the type recalled (or `none`), Candidates the types the shallow query
%   found, Matches the Type-Path pairs whose policy concluded match in the
%   collection used (`semantic`, then `episodic`; `none` when no policy
%   matched).  The recall is a value: memory_explain/2 explains it later,
%   whatever was recalled since.

memory_recall(E, recall(E, Type, Candidates, Matches, Collection)) :-
    must_be(atom, E),
    query_keys(E, Keys),
    findall(T, ( member(K, Keys), index_(K, T) ), Ts0),
    sort(Ts0, Candidates),
    partition([T]>>( type_(T, _, N, _), N >= 2 ), Candidates, Semantic, Episodic),
    (   valid_matches(Semantic, E, Ms), Ms \== []
    ->  Collection = semantic
    ;   valid_matches(Episodic, E, Ms), Ms \== []
    ->  Collection = episodic
    ;   Ms = [], Collection = none
    ),
    Matches = Ms,
    (   Ms == [] -> Type = none ; best_match(Ms, E, Type) ).

%!  recall_parts(+Recall, -Event, -Type, -Candidates, -Matches, -Collection) is det.
%
%   The parts of a recall made by memory_recall/2.

recall_parts(recall(E, T, C, M, K), E, T, C, M, K).

valid_matches(Types, E, Ms) :-
    findall(T-Path, ( member(T, Types), type_(T, G, _, _),
                      frames_match(G, E, match, Path) ), Ms).

best_match([T-_], _, T) :- !.
best_match(Ms, E, Type) :-
    map_list_to_pairs(match_rank(E), Ms, Ranked),
    keysort(Ranked, [_-(Type-_)|_]).

match_rank(E, T-Path, k(NegShared, NegConds, NegCount, Seq)) :-
    type_(T, G, Count, Seq),
    type_likeness(T, E, Shared),
    policy_of(G, P),
    last(Path, Last),
    rdr_rule(P, Last, _, Conds, _),
    length(Conds, NC),
    NegShared is -Shared, NegConds is -NC, NegCount is -Count.

%!  type_likeness(+Type, +Event, -Shared) is det.
%
%   How many leaves of Type's generic frame (leaf_paths/3, without the
%   calendar and the start of the event) Event shares.

type_likeness(T, E, Shared) :-
    type_(T, G, _, _),
    leaf_paths(G, [start_time, start_location, connected_events, other_information,
                   parameters, year, month, day, minute], PVs),
    aggregate_all(count,
                  ( member(P-V, PVs),
                    path_values(E, P, IVs),
                    path_leaf(P, Leaf),
                    member(IV, IVs), leaf_same(Leaf, V, IV) ),
                  Shared).

% The shallow query's keys: the effects of the action, by name, arity,
% sign and the classes of their first two arguments (`none` for one that
% is missing or not an object).  A type is indexed under its own classes;
% an event is looked up under its classes and all their ancestors (through
% every parent, and `thing`), so that a type generalised to fruit is found
% for an apple, and for a tomato that is a vegetable first.  The default policies
% (4.4.1) match an effect only if every argument's class is at or below
% the type's, so the key drops no type those policies could match.  The
% second argument keeps a fall, whose effects include
% not(on(orange, fruit_bowl)), from finding the types of picking an orange
% up, not(on(orange, floor)).
event_keys(E, Keys) :-
    findall(K, ( effect(E, P), predicate_key(P, K) ), Ks),
    sort(Ks, Keys).

query_keys(E, Keys) :-
    findall(key(N, Ar, Neg, C1, C2),
            ( effect(E, P), predicate_key(P, key(N, Ar, Neg, C01, C02)),
              class_or_above(C01, C1), class_or_above(C02, C2) ), Ks),
    sort(Ks, Keys).

% every class a type's argument may have been generalised to: the class,
% its ancestors through every parent, and `thing`, above everything
class_or_above(C0, C) :-
    (   C = C0
    ;   C0 \== none,
        (   world_superclass(C0, C)
        ;   C0 \== thing, C = thing
        )
    ).

effect(E, P) :-
    frame_get(E, action, A),
    frame_get(A, effects, P).

predicate_key(P, key(N, Ar, Neg, C1, C2)) :-
    frame_values(P, name, [N]),
    frame_values(P, arity, [Ar]),
    (   slot_values(P, negated, [Neg]) -> true ; Neg = false ),
    (   slot_values(P, arguments, [Args]), is_list(Args) -> true ; Args = [] ),
    argument_class(Args, 1, C1),
    argument_class(Args, 2, C2).

argument_class(Args, K, Class) :-
    (   nth1(K, Args, A), is_frame(A), slot_values(A, class, [Class0])
    ->  Class = Class0
    ;   Class = none
    ).
