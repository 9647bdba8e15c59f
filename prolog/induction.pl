:- module(induction,
          [ frame_intersection/2,       % +Generic, +Instance
            induce_policy/2,            % +Generic, +Case
            specialise/3,               % +Generic, +Case, +Path
            exception_paths/3,          % +Generic, +Case, -Paths
            try_rule/5,                 % +Policy, +Parent, +Conditions, +Conclusion, +Case
            affected_cases/3,           % +Policy, +Conditions, -Cases
            policy_violations/3,        % +Policy, +Cases, -Violations
            case_signature/2,           % +Case, -Signature
            induction_forget/1,         % +Generics
            induction_reset/0,
            unconditioned/1,            % ?Slot
            thesis_intersection/2,      % +Generic, +Instance
            thesis_induce/3,            % +Generic, +Case, +Path
            thesis_specialise/3         % +Generic, +Case, +Path
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(journal).
:- use_module(frames).
:- use_module(rdr).
:- use_module(world).
:- use_module(matching).

/** <module> Learning recall policies: induction and exceptions (chapter 5)

  - frame_intersection/2 (algorithms 40 to 43) keeps in a type's generic
    frame what a new occurrence shares with it.  Predicate items are
    paired by their name, sign and arguments (algorithm 42's pairing by
    parent, over the whole item), so an unrelated change never replaces
    the type's own; a class generalises to the least common ancestor
    (apple and banana to fruit), where the thesis would drop it; an action
    that would keep no effect keeps what it had.
  - induce_policy/2 (algorithms 44 to 47, the rule built after the loop)
    gives the type, and every nested generic frame, the rule `if match(S1),
    ..., match(Sn) then match` over its remaining slots.  Calendar fields
    (year, month, day, minute) and the start of an event (the tail of the
    previous episode) never become conditions.  Once the type's match
    rules hold three distinct cases, who or what each effect is about (the
    name of its first argument, where every occurrence had the same) is a
    condition too: `if another(action/effects/lying_in(1)/name) then
    no_match` under each of those rules (identity_exceptions/1).
  - specialise/3 corrects a type recalled for a case of another type: an
    exception `if differs(Path) then no_match` under the rule that fired,
    on a leaf path of the event where the case differs from the type (who
    or what is involved, time, place, ...; exception_paths/3 orders them,
    the most telling first).

No rule is kept that changes the conclusion of a stored cornerstone case
(try_rule/5).  A rule keeps one cornerstone per *distinct* case (equal
case_signature/2), so a type seen a thousand times has no more cornerstones
than distinct cases; adding a rule evaluates only the cases its conditions
hold for, and a rule that exists already is not re-checked: the tree does
not change.
*/

		 /*******************************
		 *   INTERSECTION (ALG. 40-43)  *
		 *******************************/

%!  frame_intersection(+Generic, +Instance) is det.
%
%   frameIntersection (algorithm 40): keep in Generic (and its nested
%   generic frames) only what Instance shares with it (see the module
%   documentation).

frame_intersection(G, I) :-
    (   already_intersected(G, I)
    ->  true
    ;   findall(S-Vs, frame_own_values(G, S, Vs), SVs),
        forall(member(S-Vs, SVs), intersect_slot(G, I, S, Vs)),
        note_intersected(G, I)
    ).

% Intersection is idempotent and a type's frames change by intersection
% only, so a generic frame that was made from an instance, or intersected
% with it, keeps what it has when intersected with it again: the shared
% action and predicate frames of a type's usual occurrences are skipped.
% Kept while the process runs (induction_forget/1 drops the entries of
% deleted frames).
:- dynamic intersected_/2.                  % Generic, Instance

already_intersected(G, I) :-
    (   frame_origin(G, I) -> true ; intersected_(G, I) ).

note_intersected(G, I) :-
    (   frame_computed(I) -> true           % events, times: seldom met again
    ;   intersected_(G, I) -> true
    ;   assertz(intersected_(G, I))
    ).

%!  induction_reset is det.
%
%   Forget what is remembered about intersections (when the knowledge
%   base is closed or opened).

induction_reset :-
    retractall(intersected_(_, _)).

%!  induction_forget(+Generics) is det.
%
%   Forget what is remembered about the generic frames Generics (which
%   are being deleted).

induction_forget(Gs) :-
    forall(member(G, Gs), retractall(intersected_(G, _))).

intersect_slot(G, I, S, GVs) :-
    (   slot_values(I, S, IVs), IVs \== []
    ->  (   slot_multivalued(G, S)
        ->  include(item_kept(IVs), GVs, Kept),
            set_changed(G, S, GVs, Kept)
        ;   GVs = [GV], IVs = [IV],
            (   intersect_value(S, GV, IV, NV)
            ->  set_changed(G, S, GVs, [NV])
            ;   frame_set(G, S, [])
            )
        )
    ;   frame_set(G, S, [])
    ).

% Only what changes is written: a type's frames are intersected at every
% label, and mostly keep what they had.
set_changed(G, S, Old, New) :-
    (   Old == New -> true ; frame_set(G, S, New) ).

% listIntersection (algorithm 42) for a multivalued slot: a frame item is
% kept (generalised) when it pairs with an item of the instance: the one
% of the same kind, name and sign whose arguments are most alike; the
% pair must leave something after intersection.
item_kept(IVs, GV) :-
    (   is_frame(GV)
    ->  findall(Score-IV, ( member(IV, IVs), is_frame(IV), pair_score(GV, IV, Score) ),
                Scored),
        Scored \== [],
        max_member(_-Best, Scored),
        ensure_generic(GV),
        had_arguments(GV, Had),
        frame_intersection(GV, Best),
        \+ empty_frame(GV),
        (   Had == true -> slot_values(GV, arguments, [_]) ; true )
    ;   memberchk(GV, IVs)
    ).

% pair_score(+GenericItem, +InstanceItem, -Score): the two can be paired,
% with Score how alike they are.  Predicates pair only with the same name,
% arity and sign (a generic that noise left without a sign pairs with
% either: a type made from such an observation could otherwise never be
% intersected again, and kept every name it had), and arguments that are
% alike at every position; their
% Score is t(Alike, Kept), Alike how alike the arguments are (the same
% frame or name, else a class in common) and Kept how many of the generic
% arguments' own values the instance's have, so that of two items alike
% by name the one that keeps the most is the partner: the intersection is
% the least general one (a robot that noise left without its class does
% not take the class from the type while another has it).  Other frames
% score t(Shared, 0), Shared their own values in common.
pair_score(G, I, Score) :-
    same_kind(G, I),
    same_name(G, I),
    (   slot_values(G, arguments, [GAs])
    ->  slot_values(I, arguments, [IAs]),
        is_list(GAs), is_list(IAs),
        length(GAs, N), length(IAs, N),
        slot_values(G, negated, GN),
        (   GN == [] -> true ; slot_values(I, negated, GN) ),
        foldl(argument_score, GAs, IAs, t(0, 0), Score)
    ;   overlap(G, I, Shared),
        Score = t(Shared, 0)
    ).

argument_score(GA, IA, t(S0, K0), t(S, K)) :-
    (   GA == IA
    ->  S is S0 + 3
    ;   is_frame(GA), is_frame(IA), same_name(GA, IA), slot_values(GA, name, [_])
    ->  S is S0 + 3
    ;   is_frame(GA), is_frame(IA),
        slot_values(GA, class, [GC]), slot_values(IA, class, [IC]),
        world_lca(GC, IC, L), L \== thing
    ->  (   world_isa(IC, GC) -> S is S0 + 2 ; S is S0 + 1 )
    ;   fail                        % nothing in common at this position
    ),
    (   is_frame(GA), is_frame(IA)
    ->  overlap(GA, IA, Kept),
        K is K0 + Kept
    ;   K = K0
    ).

% A predicate that loses its arguments in the intersection is not the same
% fact any more (on(magazine_1, table) and on(glass_3, floor) share only
% the name): it is dropped rather than kept as on/2 in general.
had_arguments(F, Had) :-
    (   slot_values(F, arguments, [_]) -> Had = true ; Had = false ).

overlap(G, I, Score) :-
    aggregate_all(count, ( frame_own_values(G, S, [V]), frame_values(I, S, [V]) ), Score).

empty_frame(F) :-
    \+ frame_own_values(F, _, _).

% slotIntersection (algorithm 41) of single values
intersect_value(class, A, B, C) :- !,
    world_lca(A, B, C).
intersect_value(_, GV, IV, GV) :-
    is_frame(GV), is_frame(IV), !,
    same_kind(GV, IV),
    ensure_generic(GV),
    (   frame_isa(GV, action), \+ effects_pair(GV, IV)
    ->  true                        % it would keep no effect: keep what it had
    ;   frame_intersection(GV, IV),
        \+ empty_frame(GV)
    ).
intersect_value(S, GV, IV, NV) :-
    is_list(GV), is_list(IV), !,
    length(GV, N), length(IV, N),
    maplist(intersect_element(S), GV, IV, NV).
intersect_value(_, V, V, V).

effects_pair(GA, IA) :-
    slot_values(GA, effects, GEs),
    slot_values(IA, effects, IEs),
    member(GE, GEs), is_frame(GE),
    member(IE, IEs), is_frame(IE),
    pair_score(GE, IE, _), !.

% Element-wise for ordered lists (predicate arguments): an object that
% differs becomes a generic object frame of their common class.
intersect_element(_, X, X, X) :- !.
intersect_element(_, GV, IV, NV) :-
    is_frame(GV), is_frame(IV),
    generic_copy(GV, NV),
    frame_intersection(NV, IV),
    % objects with nothing in common (no name, no class but `thing`) are no
    % common argument: the element, and so the list, has no intersection
    \+ empty_frame(NV),
    \+ slot_values(NV, class, [thing]).

% generic_copy(+Frame, -Generic): Frame if it is generic, else a new
% generic frame with its parent and values.  A frame in a generic's list
% may be an instance (the objects a generic predicate was made with): it
% is a copy that is intersected.
generic_copy(F, G) :-
    (   frame_kind(F, generic)
    ->  G = F
    ;   frame_parents(F, [P|_]),
        atom_concat(F, '_g', Base),
        frame_define_unique(Base, P, G),
        forall(frame_own_values(F, S, Vs), frame_set(G, S, Vs))
    ).

frame_define_unique(Base, Parent, Name) :-
    (   \+ frame_exists(Base)
    ->  Name = Base
    ;   between(2, inf, K), atomic_list_concat([Base, K], '_', Name), \+ frame_exists(Name)
    ->  true
    ),
    frame_define(Name, [Parent], []).

% Intersecting changes generic frames only (a type's frames); an instance
% here is a caller's error.  Instances inside argument lists are copied to
% generic frames first (intersect_element/4).
ensure_generic(F) :-
    frame_kind(F, generic), !.
ensure_generic(F) :-
    domain_error(generic_frame, F).

		 /*******************************
		 *   INDUCTION (ALG. 44 - 47)   *
		 *******************************/

%!  induce_policy(+Generic, +Case) is det.
%
%   induceMatchPolicy (algorithm 44, with its rule built after the loop):
%   give Generic and every nested generic frame the rule `if match(S) for
%   every slot S that still has a value then match`, as the last
%   alternative under the default, unless it has it already; then give
%   Generic the exceptions of who its action involves
%   (identity_exceptions/1).  Case is the observation (an instance) that
%   is its cornerstone, or `none`.

induce_policy(G, Case) :-
    induce_rules(G, Case),
    identity_exceptions(G).

induce_rules(G, Case) :-
    findall(S, ( frame_own_values(G, S, Vs), \+ unconditioned(S), conditionable(Vs) ), Slots),
    forall(( frame_own_values(G, S, Vs), member(V, Vs), is_frame(V),
             frame_kind(V, generic), \+ unconditioned(S) ),
           ( case_part(Case, S, V, Sub) -> induce_rules(V, Sub) ; induce_rules(V, none) )),
    (   Slots == []
    ->  true
    ;   own_policy(G),
        maplist([S, match(S)]>>true, Slots, Conds),
        rdr_root(G, Root),
        (   Case == none
        ->  (   rdr_rule(G, _, Root, Conds, match) -> true
            ;   rdr_add(G, Root, Conds, match, induced, _)
            )
        ;   ignore(try_rule(G, Root, Conds, match, Case))
        )
    ).

% Who the action involves.  The default policy of an object (4.4.1) tests
% its class, and the induced rule is an alternative after the default rule
% a type copied, so a type learned from the occurrences of one individual
% (Harold goes to bed) also matched those of another of its class
% (Margaret does) until a trainer corrected a wrong recall.  Once the
% type's match rules hold identity_cases/1 distinct cases as cornerstones
% (occurrences that differ in something a policy sees: the time, the
% place, another name; the occurrence that made the type is not one), a
% name that the first argument of one of its effects still has (who or
% what the effect is about: lying_in(harold, bed_7), not the bed, nor the
% floor of on(glass_1, floor)) is a condition: every
% rule under the root that concludes match gets the exception `if
% another(action/effects/lying_in(1)/name) then no_match` (another
% individual there; a case without such an effect is left to the rule,
% as one of several effects may match), unless it would change the
% conclusion for a cornerstone (try_rule/5).  The exception tests a value
% the type keeps only while every occurrence has it: once an occurrence
% with another individual is intersected, the type has no name at that
% path and the exception never holds (path_differs/3).
identity_exceptions(G) :-
    (   rdr_exists(G),
        identity_evidence(G),
        identity_paths(G, Paths),
        Paths \== []
    ->  rdr_root(G, Root),
        findall(R, rdr_rule(G, R, Root, _, match), Rules),
        forall(( member(R, Rules), member(P, Paths) ), identity_exception(G, R, P))
    ;   true
    ).

%   identity_cases(-N): the distinct cases a type's match rules hold
%   before who or what its effects are about is a condition.  Three, as a
%   type is recalled after three occurrences: two equally likely
%   individuals of a class are in all three by chance one time in four,
%   and that costs recalls only until an occurrence with the other is
%   labelled.
identity_cases(3).

identity_evidence(G) :-
    identity_cases(K),
    aggregate_all(count, limit(K, distinct(C, match_cornerstone(G, C))), N),
    N >= K.

match_cornerstone(G, C) :-
    rdr_rule(G, Id, _, _, match),
    rdr_cornerstone(G, Id, C),
    is_frame(C).

% identity_paths(+Generic, -Paths): action/effects/Sel/name for each
% effect whose first argument still has a name (Sel its selector, on(1)
% or not(on(1)))
identity_paths(G, Paths) :-
    findall(action/effects/Sel/name,
            ( slot_values(G, action, [A]), is_frame(A),
              slot_values(A, effects, Es), member(E, Es), is_frame(E),
              predicate_parts(E, Name, [First|_]),
              is_frame(First), slot_values(First, name, [_]),
              predicate_sign(E, Neg),
              Sel0 =.. [Name, 1], signed(Neg, Sel0, Sel) ),
            Ps),
    sort(Ps, Paths).

identity_exception(G, R, P) :-
    (   rdr_rule(G, _, R, [another(P)], no_match)
    ->  true
    ;   ignore(try_rule(G, R, [another(P)], no_match,
                        'the same individual in every occurrence'))
    ).

% A value is worth a condition unless it is a frame with nothing left to
% condition on (a time frame that kept only its calendar fields).
conditionable(Vs) :-
    \+ ( Vs = [V], is_frame(V), frame_kind(V, generic),
         \+ ( frame_own_values(V, S, _), \+ unconditioned(S) ) ).

case_part(Case, S, V, Sub) :-
    Case \== none,
    slot_values(Case, S, IVs),
    member(Sub, IVs), is_frame(Sub), same_kind(V, Sub), !.

%!  unconditioned(?Slot) is nondet.
%
%   Slots never made conditions by induction or exceptions: calendar
%   identity, the start of the event (the tail of the previous episode),
%   connected events and other information.

unconditioned(S) :- calendar(S).
unconditioned(start_time).
unconditioned(start_location).
unconditioned(connected_events).
unconditioned(other_information).
unconditioned(parameters).

calendar(year).
calendar(month).
calendar(day).
calendar(minute).

		 /*******************************
		 *          EXCEPTIONS          *
		 *******************************/

%!  specialise(+Generic, +Case, +Path) is det.
%
%   The type Generic was recalled for Case, of another type, by the rules
%   Path: add an exception `if differs(P) then no_match` under the rule
%   that fired, on the first path P of exception_paths/3 for which no
%   cornerstone case changes its conclusion.  When no path will do,
%   nothing is added (a trainer must tell them apart).

specialise(G, E, Path) :-
    last(Path, Last),
    own_policy(G),
    exception_paths(G, E, Paths),
    (   member(DP, Paths),
        try_rule(G, Last, [differs(DP)], no_match, E)
    ->  true
    ;   true
    ).

%!  exception_paths(+Generic, +Case, -Paths) is det.
%
%   The leaf paths of Generic where Case differs from it (path_differs/3),
%   most telling first: who or what the effects involve (the names of
%   their arguments), the day of the week and part of the day, the place,
%   the classes involved, what held before (preconditions), the hour, the
%   rest.  Unconditioned slots are left out.

exception_paths(G, E, Paths) :-
    findall(S, unconditioned(S), Exclude),
    leaf_paths(G, Exclude, PVs),
    pairs_keys(PVs, Ps0),
    sort(Ps0, Ps1),
    include(path_differs(G, E), Ps1, Ps2),
    map_list_to_pairs(path_rank, Ps2, Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Paths).

path_rank(P, R) :-
    (   rank_of(P, R0) -> R = R0 ; R = 9 ).

rank_of(action/effects/_/name, 1).
rank_of(end_time/weekday, 2).
rank_of(end_time/part_of_day, 3).
rank_of(end_location/room_name, 4).
rank_of(action/effects/_/class, 5).
rank_of(action/preconditions/_/name, 6).
rank_of(action/preconditions/_/class, 7).
rank_of(end_time/hour, 8).

		 /*******************************
		 *    CHAPTER 5 AS WRITTEN      *
		 *******************************/

% The thesis's own induction, for experiments that compare it with the
% project's (training.pl, mode `thesis`).  It differs from the above
% exactly by the deviations the README lists: a value that differs is
% dropped (a class too, where the project keeps the least common
% ancestor), every slot may become a condition, a list is intersected as
% a set (algorithm 42), the induced rule goes under the last rule that
% fired, and a wrong match gets an exception with the conditions of the
% rule that fired (6.2.3.1, "if match(action) then no_match").

%!  thesis_intersection(+Generic, +Instance) is det.
%
%   frameIntersection (algorithms 40 to 43) as written: keep, slot by
%   slot, what Instance shares with Generic; a slot with nothing in common
%   is removed.  Frames in a list pair with the first frame of the same
%   parent in the other list (the thesis pairs every two and keeps every
%   intersection: a generic frame here is one frame, so it keeps one).

thesis_intersection(G, I) :-
    ensure_generic(G),
    findall(S-Vs, frame_own_values(G, S, Vs), SVs),
    forall(member(S-GVs, SVs), thesis_slot(G, I, S, GVs)).

thesis_slot(G, I, S, GVs) :-
    slot_values(I, S, IVs),
    (   IVs == []
    ->  Kept = []
    ;   slot_multivalued(G, S)
    ->  thesis_list(GVs, IVs, Kept)
    ;   GVs = [GV], IVs = [IV], thesis_value(GV, IV, NV)
    ->  Kept = [NV]
    ;   Kept = []
    ),
    set_changed(G, S, GVs, Kept).

% slotIntersection (algorithm 41)
thesis_value(GV, IV, NV) :-
    is_frame(GV), !,
    is_frame(IV), same_kind(GV, IV),
    (   frame_kind(GV, generic)
    ->  NV = GV,
        thesis_intersection(NV, IV),
        \+ empty_frame(NV)
    ;   % an instance is copied first; a copy that would be left empty is
        % never made (tried in a snapshot: deleting frames is slow in a
        % knowledge base of many frames)
        snapshot(( generic_copy(GV, C), thesis_intersection(C, IV), \+ empty_frame(C) )),
        generic_copy(GV, NV),
        thesis_intersection(NV, IV)
    ).
thesis_value(GV, IV, NV) :-
    is_list(GV), !,
    is_list(IV),
    thesis_list(GV, IV, NV),
    NV \== [].
thesis_value(V, V, V).

% listIntersection (algorithms 42 and 43): frames paired by parent, lists
% with lists, atoms kept when the other list has them; in the order of
% the generic's list.
thesis_list(GVs, IVs, Kept) :-
    foldl(thesis_item(IVs), GVs, Kept, []).

% The partner is the first one the item shares something with.  An
% intersection changes the generic frame, so each partner is tried in a
% snapshot (its changes discarded) and only the one chosen is intersected.
thesis_item(IVs, GV, Kept0, Kept) :-
    (   is_frame(GV)
    ->  (   member(IV, IVs), is_frame(IV), same_kind(GV, IV),
            snapshot(thesis_value(GV, IV, _))
        ->  thesis_value(GV, IV, NV),
            Kept0 = [NV|Kept]
        ;   Kept0 = Kept
        )
    ;   is_list(GV)
    ->  (   member(IV, IVs), is_list(IV),
            snapshot(( thesis_list(GV, IV, NV0), NV0 \== [] ))
        ->  thesis_list(GV, IV, NV),
            Kept0 = [NV|Kept]
        ;   Kept0 = Kept
        )
    ;   memberchk(GV, IVs)
    ->  Kept0 = [GV|Kept]
    ;   Kept0 = Kept
    ).

%!  thesis_induce(+Generic, +Case, +Path) is det.
%
%   induceMatchPolicy (algorithms 44 to 47) as written: for Generic and
%   every generic frame nested in it, the rule `if match(S) for every
%   slot S with a value then match`, added as an exception to the last
%   rule that fired for Case (Path, root first; for a nested frame, its
%   own last rule for the part of Case it pairs with) unless that rule
%   has it already.

thesis_induce(G, Case, Path) :-
    forall(( frame_own_values(G, S, Vs), member(V, Vs), is_frame(V),
             frame_kind(V, generic) ),
           thesis_induce_part(Case, S, V)),
    % induceMatchPolicyList (algorithm 45): the frames of a list, paired
    % with the case's element at the same place
    forall(( frame_own_values(G, S, [L]), is_list(L),
             nth1(K, L, V), is_frame(V), frame_kind(V, generic) ),
           thesis_induce_element(Case, S, K, V)),
    findall(match(S), frame_own_values(G, S, _), Conds),
    (   Conds == []
    ->  true
    ;   own_policy(G),
        last(Path, Last),
        (   (   rdr_rule(G, Last, _, Conds, match)      % the rule that fired
            ;   rdr_rule(G, _, Last, Conds, match)      % or one of its exceptions
            )
        ->  true                    % the rule is there already (5.2.4)
        ;   rdr_add(G, Last, Conds, match, Case, _)
        )
    ).

thesis_induce_part(Case, S, V) :-
    (   case_part(Case, S, V, Sub)
    ->  frames_match(V, Sub, _, SubPath)
    ;   Sub = none,
        policy_of(V, P), rdr_root(P, Root), SubPath = [Root]
    ),
    thesis_induce(V, Sub, SubPath).

thesis_induce_element(Case, S, K, V) :-
    (   Case \== none,
        slot_values(Case, S, [IL]), is_list(IL),
        nth1(K, IL, Sub), is_frame(Sub), same_kind(V, Sub)
    ->  frames_match(V, Sub, _, SubPath)
    ;   Sub = none,
        policy_of(V, P), rdr_root(P, Root), SubPath = [Root]
    ),
    thesis_induce(V, Sub, SubPath).

%!  thesis_specialise(+Generic, +Case, +Path) is det.
%
%   A wrong match, corrected as 6.2.3.1 describes: under the rule that
%   fired, an exception with its conditions and the conclusion no_match,
%   unless it has one already.

thesis_specialise(G, Case, Path) :-
    last(Path, Last),
    own_policy(G),
    rdr_rule(G, Last, _, Conds, _),
    (   rdr_rule(G, _, Last, Conds, no_match)
    ->  true
    ;   rdr_add(G, Last, Conds, no_match, Case, _)
    ).

		 /*******************************
		 *     RULES AND CORNERSTONES   *
		 *******************************/

%!  try_rule(+Policy, +Parent, +Conditions, +Conclusion, +Case) is semidet.
%
%   Add `if Conditions then Conclusion` under rule Parent with Case as its
%   cornerstone, unless it makes a stored cornerstone case conclude other
%   than its own rule (fails, leaving the policy as it was).  Only the
%   cases that satisfy Conditions can change (affected_cases/3), so only
%   they are evaluated.  A rule that exists already gets Case as a
%   cornerstone if no cornerstone of it is the same case
%   (case_signature/2), and nothing is re-checked: the tree is unchanged.

try_rule(P, Parent, Conds, Concl, Case) :-
    msort(Conds, Sorted),
    case_signature(Case, Sig),
    (   rdr_rule(P, Id, Parent, Sorted, Concl)
    ->  rdr_add_cornerstone(P, Id, Case, Sig)
    ;   affected_cases(P, Conds, Cases),
        policy_violations(P, Cases, Before),
        rdr_add(P, Parent, Conds, Concl, Case, Sig, Id),
        policy_violations(P, Cases, After),
        (   ord_subset(After, Before)
        ->  true
        ;   rdr_remove(P, Id),
            fail
        )
    ).

%!  affected_cases(+Policy, +Conditions, -Cases) is det.
%
%   The cornerstone cases of Policy (a frame's own policy) for which every
%   condition holds: a new rule with these conditions can change the
%   conclusion of these cases and no other.  The cheap conditions
%   (differs/1) are tested first.

affected_cases(P, Conds, Cases) :-
    partition(cheap_condition, Conds, Cheap, Dear),
    append(Cheap, Dear, Ordered),
    findall(C, ( rdr_cornerstone(P, _, C), is_frame(C) ), Cs0),
    sort(Cs0, Cs),
    include(all_hold(P, Ordered), Cs, Cases).

cheap_condition(differs(_)).
cheap_condition(another(_)).

all_hold(P, Conds, C) :-
    forall(member(Cond, Conds), condition_holds(P, C, Cond)).

%!  policy_violations(+Policy, +Cases, -Violations) is det.
%
%   The cornerstone cases among Cases that Policy does not conclude as the
%   rule they are the latest cornerstone of (sorted).

policy_violations(P, Cases, Vs) :-
    findall(C, ( member(C, Cases),
                 latest_rule(P, C, Id),
                 rdr_rule(P, Id, _, _, Expected),
                 frames_match(P, C, Got, _), Got \== Expected ), Vs0),
    sort(Vs0, Vs).

latest_rule(P, C, Id) :-
    aggregate_all(max(I), rdr_cornerstone(P, I, C), Id),
    integer(Id).

%!  case_signature(+Case, -Signature) is det.
%
%   What a policy can see of Case: the values of its conditionable slots,
%   sorted, where a computed frame (a time, a place, an event) stands for
%   its own signature and a stored frame for itself (action and predicate
%   frames are shared by equal content, so equal names are equal cases).
%   Two occurrences with equal signatures are one case to a policy: the
%   same glass falling on Mondays at ten is one case whatever the date.
%   `none` and non-frames are their own signature.

case_signature(Case, Sig) :-
    (   is_frame(Case)
    ->  findall(S=K, ( frame_own_values(Case, S, Vs), \+ unconditioned(S),
                       member(V, Vs), value_key(V, K) ), Keys),
        msort(Keys, Sig)
    ;   Sig = Case
    ).

value_key(V, K) :-
    (   atom(V), frame_computed(V)
    ->  case_signature(V, K)
    ;   K = V
    ).
