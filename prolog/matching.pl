:- module(matching,
          [ matching_init/0,
            policy_of/2,                % +Frame, -Policy
            own_policy/1,               % +Frame
            frames_match/4,             % +Generic, +Instance, -Conclusion, -Path
            condition_holds/3,          % +Generic, +Instance, +Condition
            is_frame/1,                 % @Term
            same_kind/2,                % +Frame1, +Frame2
            same_name/2,                % +Frame1, +Frame2
            slot_values/3,              % +Frame, +Slot, -Values
            path_values/3,              % +Frame, +Path, -Values
            path_steps/2,               % +Path, -Steps
            selector/4,                 % +Selector, -Name, -Negated, -Position
            predicate_sign/2,           % +Predicate, -Negated
            predicate_parts/3,          % +Frame, -Name, -Arguments
            signed/3,                   % +Negated, +Selector0, -Selector
            path_differs/3,             % +Generic, +Instance, +Path
            path_another/3,             % +Generic, +Instance, +Path
            path_leaf/2,                % +Path, -Leaf
            leaf_paths/3,               % +Frame, +Exclude, -PathValues
            leaf_paths/4,               % +Frame, +Exclude, +Options, -PathValues
            leaf_same/3,                % +Leaf, +GenericValue, +InstanceValue
            matching_memo_added/1,      % -Added
            matching_memo_keep/1        % +Added
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(journal).
:- use_module(cache).
:- use_module(frames).
:- use_module(rdr).
:- use_module(world).
:- use_module(policies).

/** <module> Frame matching (algorithms 29 to 36)

A frame's recall policy is a Ripple-Down Rule (rdr.pl) whose conditions
are tested on a generic frame G (the type) and an instance I (the case):

  - match(Slot): the slot's values match (doSlotsMatch, algorithm 30),
    recursing into frames with their own policies (doFramesMatch,
    algorithm 29); the items of a multivalued slot are alternatives, and
    match when some pair of the same kind matches; a list (the arguments
    of a predicate) matches element-wise (algorithm 31); a class matches
    its subclasses.
  - mismatch(Slot): match(Slot) does not hold (algorithm 36's false).
  - differs(Path): the case has none of the values the type has at Path
    (see path_values/3); a class differs when the case's is not the type's
    or below it.
  - another(Path): the case has values at Path and differs(Path): it has
    another individual (or value) where the type has one, not merely none
    (an effect it lacks, of the several an action's effects may match).

A frame without a policy of its own uses that of its nearest ancestor,
down to the default policies of section 4.4.1 (matching_init/0).

A *path* names leaves of a frame through nested frames, written with `/`:
`end_time/weekday`, `end_location/room_name`, or, through the predicate
items of a multivalued slot, `action/effects/at_house(1)/name`: the name
of the first argument of every at_house effect (`not(on(1))` selects the
negated on items).

```
?- frames_match(jack_visits, event_7, Conclusion, Path).
Conclusion = match, Path = [1, 2].
```
*/

		 /*******************************
		 *       DEFAULT POLICIES       *
		 *******************************/

%!  matching_init is det.
%
%   Give the generic frames of the core ontology the default recall
%   policies of section 4.4.1, if missing.  They are rebuilt at every
%   start and never journaled.

matching_init :-
    journal_suspended(
        forall(default_policy(F, Conds), ensure_default(F, Conds))).

ensure_default(F, Conds) :-
    (   rdr_exists(F)
    ->  true
    ;   rdr_new(F, no_match, default),
        (   Conds == none
        ->  true
        ;   rdr_add(F, 1, Conds, match, 'the default policy (4.4.1)', _)
        )
    ).

default_policy(event, [match(action)]).
default_policy(action, [match(preconditions), match(effects)]).
default_policy(predicate, [match(name), match(arity), match(arguments), match(negated)]).
default_policy(object, [match(class)]).
default_policy(time, none).                 % time never matches by default
default_policy(location, [match(room_name)]).
default_policy(temporal_relation, [match(relation)]).
default_policy(connected_event, [match(event), match(temporal_relation)]).

%!  policy_of(+Frame, -Policy) is det.
%
%   The policy used for Frame: its own, else that of its nearest ancestor
%   that has one.
%
%   @error existence_error(policy, Frame) if none has one.

policy_of(F, P) :-
    (   rdr_exists(F)
    ->  P = F
    ;   frame_ancestors(F, As),
        member(P, As), rdr_exists(P)
    ->  true
    ;   existence_error(policy, F)
    ).

%!  own_policy(+Frame) is det.
%
%   Give Frame a copy of the policy it inherits, unless it has its own.

own_policy(F) :-
    (   rdr_exists(F)
    ->  true
    ;   policy_of(F, P),
        rdr_copy(P, F)
    ).

		 /*******************************
		 *           MATCHING           *
		 *******************************/

%!  frames_match(+Generic, +Instance, -Conclusion, -Path) is det.
%
%   doFramesMatch (algorithm 29): Conclusion (`match` or `no_match`) of the
%   policy of Generic for Instance, run as its compiled clauses
%   (policies.pl); Path the rules reached, root first.

frames_match(G, I, Concl, Path) :-
    memo_generation(Gen),
    cache_key(Gen, G-I, H),
    (   memo_(H, Gen, G, I, Concl0, Path0)
    ->  Concl = Concl0, Path = Path0
    ;   frames_volatile_reads(V0),
        policy_of(G, P),
        policy_call(P, G, I, Concl, Rule),
        rdr_path(P, Rule, Path),
        memo_add(V0, memo_(H, Gen, G, I, Concl, Path))
    ).

% Matching is a function of the frames, the policies and the class
% hierarchy: its results are kept while none of them changes, so that the
% clauses of a policy, which test a condition again in each clause that
% needs it, the candidates of one recall, which share nested frames, and
% the recalls of events that share their action frames (events.pl) do not
% match the same pair twice, nor a recall's candidates read the same path
% of the event again.  A new frame (an event and its action) changes
% none of them (frames_generation/1).  A result computed from a value an
% if_needed procedure gave is not kept (frames_volatile_reads/1).  At most
% 200,000 results are kept; then the memo starts again.  Each fact holds
% the generation of what matching reads (matching_changes) it was computed
% at, first hashed with the pair it is about (cache.pl): a lookup asks for
% the current generation's, so an older fact is never seen and a change
% retracts nothing.
:- dynamic
    memo_/6,                        % Key, Generation, Generic, Instance, Conclusion, Path
    memo_slot_/6,                   % Key, Generation, Generic, Instance, Condition, Holds
    memo_path_/5.                   % Key, Generation, Frame, Path, Values

memo_generation(Gen) :-
    journal_watch_generation(matching_changes, Gen).

:- initialization(journal_watch(matching_changes,
                                [ watch(frames_changes), rdr:rule_/5,
                                  world:subclass_/2, world:object_/2 ])).

memo_clear :-
    retractall(memo_(_, _, _, _, _, _)),
    retractall(memo_slot_(_, _, _, _, _, _)),
    retractall(memo_path_(_, _, _, _, _)).

% memo_add(+VolatileReads0, +Fact): keep Fact unless a value it was
% computed from came from an if_needed procedure (frames_volatile_reads/1)
memo_add(V0, Fact) :-
    (   frames_volatile_reads(V0)
    ->  cache_add(matching_memo, 200000, memo_clear, Fact)
    ;   true
    ).

%!  matching_memo_added(-Added) is det.
%
%   Inside a transaction that will be undone (a supposition,
%   journal_hypothetical/1): what matching memoised in it, with the
%   generation of what matching reads it was computed at, for
%   matching_memo_keep/1 to keep once the transaction is undone.

matching_memo_added(memo(Gen, Facts)) :-
    memo_generation(Gen),
    transaction_updates(Updates),
    findall(F, ( member(assertz(Ref), Updates),
                 clause_property(Ref, predicate(PI)),
                 memo_predicate(PI),
                 clause(F, true, Ref),
                 arg(2, F, Gen) ),
            Facts).

memo_predicate(matching:memo_/6).
memo_predicate(matching:memo_slot_/6).
memo_predicate(matching:memo_path_/5).

%!  matching_memo_keep(+Added) is det.
%
%   After the transaction of matching_memo_added/1 was undone: memoise
%   again what it had memoised about frames that exist outside it, when
%   nothing matching reads changed in it (the generation it was computed
%   at is the one now).  A match of two stored frames computed while a
%   cue was supposed is the match outside the supposition, so that a
%   cue's recall does not match them again the next time; what involves
%   a frame of the supposition is gone with it.

matching_memo_keep(memo(Gen, Facts)) :-
    must_be(list, Facts),
    (   memo_generation(Gen)
    ->  forall(( member(F, Facts), memo_kept(F) ),
               cache_add(matching_memo, 200000, memo_clear, F))
    ;   true
    ).

memo_kept(memo_(H, Gen, G, I, C, P)) :-
    frame_exists(G), frame_exists(I),
    \+ memo_(H, Gen, G, I, _, _),
    ground(C-P).
memo_kept(memo_slot_(H, Gen, G, I, C, R)) :-
    frame_exists(G), frame_exists(I),
    \+ memo_slot_(H, Gen, G, I, C, _),
    ground(R).
memo_kept(memo_path_(H, Gen, F, Path, Vs)) :-
    frame_exists(F),
    \+ memo_path_(H, Gen, F, Path, _),
    ground(Vs).

%!  condition_holds(+Generic, +Instance, +Condition) is semidet.
%
%   Condition of a rule of Generic's policy holds for Instance (see the
%   module documentation for the conditions).

condition_holds(G, I, match(S)) :- !, memo_condition(G, I, match(S)).
condition_holds(G, I, differs(Path)) :- !, memo_condition(G, I, differs(Path)).
condition_holds(G, I, another(Path)) :- !, memo_condition(G, I, another(Path)).
condition_holds(G, I, mismatch(S)) :- !, \+ memo_condition(G, I, match(S)).
condition_holds(_, _, true).

% Conditions are memoised as frames_match/4 is: each clause of a policy
% tests its ancestors' conditions again.
memo_condition(G, I, C) :-
    memo_generation(Gen),
    cache_key(Gen, G-I-C, H),
    (   memo_slot_(H, Gen, G, I, C, R)
    ->  R == true
    ;   frames_volatile_reads(V0),
        (   condition(C, G, I)
        ->  memo_add(V0, memo_slot_(H, Gen, G, I, C, true))
        ;   memo_add(V0, memo_slot_(H, Gen, G, I, C, false)),
            fail
        )
    ).

condition(match(S), G, I) :- slot_match(G, I, S).
condition(differs(Path), G, I) :- path_differs(G, I, Path).
condition(another(Path), G, I) :- path_another(G, I, Path).

% doSlotsMatch (algorithm 30) over the values of a slot
slot_match(G, I, S) :-
    slot_values(G, S, GVs), GVs \== [],
    slot_values(I, S, IVs), IVs \== [],
    (   slot_multivalued(G, S)
    ->  member(GV, GVs), member(IV, IVs),
        item_match(S, GV, IV)
    ->  true
    ;   GVs = [GV], IVs = [IV],
        item_match(S, GV, IV)
    ).

item_match(class, GV, IV) :- !, world_isa(IV, GV).
item_match(_, GV, IV) :-
    is_frame(GV), is_frame(IV), !,
    same_kind(GV, IV),
    frames_match(GV, IV, match, _).
item_match(S, GV, IV) :-
    is_list(GV), is_list(IV), !,
    maplist(item_match(S), GV, IV).         % algorithm 31: element-wise
item_match(_, V, V).

%!  is_frame(@Term) is semidet.
%
%   Term is the name of a frame.

is_frame(X) :- atom(X), frame_exists(X).

%!  same_kind(+Frame1, +Frame2) is semidet.
%
%   pairInstances (algorithm 34): the two frames have the same (first)
%   parent.  A generic frame made from an instance (createFrameSubclass)
%   has the instance's parents, so it pairs with what the instance pairs
%   with.

same_kind(G, I) :-
    frame_parents(G, [P|_]), frame_parents(I, [P|_]), !.

%!  same_name(+Frame1, +Frame2) is semidet.
%
%   The two frames have the same `name` (true if the first has none).

same_name(G, I) :-
    (   slot_values(G, name, [N]) -> slot_values(I, name, [N]) ; true ).

%!  slot_values(+Frame, +Slot, -Values) is det.
%
%   The values of Slot in Frame (frame_values/3), [] for a slot the frame
%   does not have.

slot_values(F, S, Vs) :-
    frame_slot_values(F, S, Vs).

		 /*******************************
		 *            PATHS             *
		 *******************************/

%!  path_values(+Frame, +Path, -Values) is det.
%
%   The leaf values of Frame at Path (see the module documentation),
%   sorted; [] when Frame has nothing there.

path_values(F, Path, Vs) :-
    memo_generation(Gen),
    cache_key(Gen, F-Path, H),
    (   memo_path_(H, Gen, F, Path, Vs0)
    ->  Vs = Vs0
    ;   frames_volatile_reads(V0),
        path_steps(Path, Steps),
        findall(V, steps_value(Steps, F, V), Vs1),
        sort(Vs1, Vs),
        memo_add(V0, memo_path_(H, Gen, F, Path, Vs))
    ).

%!  path_steps(+Path, -Steps) is det.
%
%   Steps is the list of the slots and selectors of Path (A/B/C, written
%   left-associative as leaf_paths/3 gives it): `[A, B, C]`.

path_steps(Path, Steps) :-
    path_steps(Path, [], Steps).

path_steps(P, Acc, Steps) :-
    (   compound(P), P = A/B
    ->  path_steps(A, [B|Acc], Steps)
    ;   Steps = [P|Acc]
    ).

steps_value([S], F, V) :- !,
    atom(S),
    slot_values(F, S, Vs),
    member(V, Vs), \+ is_frame(V).
steps_value([S, Sel|Rest], F, V) :-
    selector(Sel, Name, Neg, K), !,
    slot_values(F, S, Items),
    member(P, Items), is_frame(P),
    slot_values(P, name, [Name]),
    predicate_sign(P, Neg),
    slot_values(P, arguments, [Args]), is_list(Args),
    nth1(K, Args, A), is_frame(A),
    steps_value(Rest, A, V).
steps_value([S|Rest], F, V) :-
    atom(S),
    slot_values(F, S, Vs),
    member(Sub, Vs), is_frame(Sub),
    steps_value(Rest, Sub, V).

%!  selector(+Selector, -Name, -Negated, -Position) is semidet.
%
%   Selector is a path step into argument Position of a predicate named
%   Name, negated (`true`) or not (`false`): `on(2)`, `not(on(2))`.

selector(not(Sel), Name, true, K) :- !,
    selector(Sel, Name, false, K).
selector(Sel, Name, false, K) :-
    compound(Sel),
    compound_name_arguments(Sel, Name, [K]),
    integer(K).

%!  predicate_sign(+Predicate, -Negated) is det.
%
%   Negated is the `negated` value of the predicate frame Predicate,
%   `false` when it has none.

predicate_sign(P, Neg) :-
    (   slot_values(P, negated, [N0]) -> N0 = Neg ; Neg = false ).

%!  path_differs(+Generic, +Instance, +Path) is semidet.
%
%   Generic has values at Path and Instance has none of them (for a
%   `class` leaf: none at or below them).

path_differs(G, I, Path) :-
    path_values(G, Path, GVs), GVs \== [],
    path_values(I, Path, IVs),
    path_leaf(Path, Leaf),
    \+ ( member(GV, GVs), member(IV, IVs), leaf_same(Leaf, GV, IV) ).

%!  path_another(+Generic, +Instance, +Path) is semidet.
%
%   Instance has values at Path, and none of Generic's (path_differs/3).

path_another(G, I, Path) :-
    path_values(I, Path, IVs), IVs \== [],
    path_differs(G, I, Path).

%!  path_leaf(+Path, -Leaf) is det.
%
%   Leaf is the last slot of Path.

path_leaf(Path, Leaf) :-
    (   compound(Path), Path = _/Leaf -> true ; Leaf = Path ).

%!  leaf_same(+Leaf, +GenericValue, +InstanceValue) is semidet.
%
%   The instance's value at a leaf slot is the generic's: equal, or for
%   `class` the same class or one below it.

leaf_same(class, GV, IV) :- !, world_isa(IV, GV).
leaf_same(_, V, V).

%!  leaf_paths(+Frame, +Exclude, -PathValues) is det.
%
%   PathValues lists Path-Value for every leaf of Frame reached through
%   nested frames and, for multivalued slots of predicate frames, through
%   the arguments of each item (selectors as in path_values/3).  A slot in
%   the list Exclude is not entered at any depth.  Frames are visited once
%   per path, so the walk ends on any frame graph.

leaf_paths(F, Exclude, PVs) :-
    leaf_paths(F, Exclude, [], PVs).

%!  leaf_paths(+Frame, +Exclude, +Options, -PathValues) is det.
%
%   As leaf_paths/3, with Options:
%
%     - items(true): a Path-Value reached through several list items (two
%       `holding` effects of one action) is listed once for each of them,
%       where leaf_paths/3 lists it once;
%     - predicate_slots(true): a predicate entered through its arguments
%       has its other slots (own or inherited) but name, arguments and
%       negated (its arity) as leaves too, under the selector of its name
%       (`not(Name)` when negated): `effects/holding/arity`, a path for
%       counting leaves that path_values/3 does not read.
%
%   A predicate frame without a name or arguments is walked as any other
%   frame (its `negated` a leaf, its arguments not entered).
%
%   @error type_error(boolean, V) for an option value other than true or
%   false.

leaf_paths(F, Exclude, Options, PVs) :-
    must_be(list, Exclude),
    must_be(list, Options),
    option(items(Items), Options, false),
    must_be(boolean, Items),
    option(predicate_slots(Own), Options, false),
    must_be(boolean, Own),
    findall(P-V, leaf_path(F, Exclude, Own, [F], [], P, V), PVs0),
    (   Items == true
    ->  PVs = PVs0
    ;   list_to_set(PVs0, PVs)
    ).

% leaf_path(+Frame, +Exclude, +Own, +Seen, +Prefix, -Path, -Value): the
% path is built from the top down, Prefix the steps above Frame ([] at
% the top), so that no path is taken apart again at every level
leaf_path(F, Exclude, Own, Seen, Prefix, Path, V) :-
    frame_own_or_inherited(F, S, Vs),
    \+ memberchk(S, Exclude),
    path_step(Prefix, S, PS),
    member(X, Vs),
    (   is_frame(X)
    ->  \+ memberchk(X, Seen),
        (   predicate_parts(X, Name, Args)
        ->  predicate_sign(X, Neg),
            (   nth1(K, Args, A), is_frame(A), \+ memberchk(A, Seen),
                Sel0 =.. [Name, K],
                signed(Neg, Sel0, Sel),
                leaf_path(A, Exclude, Own, [A, X|Seen], PS/Sel, Path, V)
            ;   Own == true,
                frame_own_or_inherited(X, PS2, PVs),
                \+ memberchk(PS2, [name, arguments, negated|Exclude]),
                member(V, PVs), \+ is_frame(V), \+ is_list(V),
                signed(Neg, Name, Sel),
                Path = PS/Sel/PS2
            )
        ;   leaf_path(X, Exclude, Own, [X|Seen], PS, Path, V)
        )
    ;   \+ is_list(X),
        Path = PS, V = X
    ).

% path_step(+Prefix, +Step, -Path): Prefix/Step, `/` left-associative
path_step([], S, S) :- !.
path_step(Prefix, S, Prefix/S).

%!  signed(+Negated, +Selector0, -Selector) is det.
%
%   Selector is the path step Selector0 into a predicate negated
%   (`true`: `not(Selector0)`) or not.

signed(true, Sel, not(Sel)) :- !.
signed(_, Sel, Sel).

%!  predicate_parts(+Frame, -Name, -Arguments) is semidet.
%
%   Frame is a predicate frame with a name and a list of arguments, the
%   kind leaf paths enter through its arguments' selectors.

predicate_parts(X, Name, Args) :-
    slot_values(X, arguments, [Args]), is_list(Args),
    slot_values(X, name, [Name]).

frame_own_or_inherited(F, S, Vs) :-
    frame_slot_names(F, Ss),
    member(S, Ss),
    slot_values(F, S, Vs), Vs \== [].

