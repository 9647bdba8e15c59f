:- module(episodic,
          [ memory_init/0,
            memory_background/1,        % +Scenario
            memory_observe/5,           % +Iso, +Seconds, +Region, +Atoms, -Result
            memory_recall/2,            % +Event, -Recall
            memory_train/3,             % +Event, +Label, +Recall
            memory_types/1,             % -Types
            memory_type/3,              % ?Type, ?Generic, ?Count
            memory_rules/2,             % +Type, -Lines
            memory_explain/2,           % +Recall, -Lines  (the last recalled event's)
            memory_event/5,             % ?Event, ?Seconds, ?Iso, ?Critical, ?Kind
            frames_match/4,             % +Generic, +Instance, -Conclusion, -Path
            frame_intersection/2,       % +Generic, +Instance
            induce_policy/2,            % +Generic, +Case
            policy_of/2                 % +Frame, -Policy
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(journal).
:- use_module(frames).
:- use_module(ontology).
:- use_module(rdr).
:- use_module(world).
:- use_module(topo).

/** <module> Episodic memory: events, recall by per-type RDRs, training

Critical actions become event frames (algorithm 20): the critical action
with its preconditions and effects as predicate frames whose arguments are
object frames, the start and end time and location, and the connected
events of the same sequence with their Allen relation.

Each event type is a generic frame made from its first occurrence
(createFrameSubclass, algorithm 14) and has a recall policy, a Ripple-Down
Rule stored with rdr.pl; a frame without a policy of its own uses that of
its nearest ancestor, down to the default policies of section 4.4.1.

Recall (algorithm 27) is two-phase: a shallow indexed query finds the types
that share an effect with the observation, then their policies are
evaluated, the semantic collection (types seen more than once) first, then
the episodic one.  Frame matching follows algorithms 29 to 36: a condition
match(Slot) holds when the slot's values match, recursing into frames with
their own policies; the items of a multivalued slot match when some pair
matches (pairing frames by parent); a list is matched element-wise; a class
matches its subclasses.

Training from a label: a new type is made by createFrameSubclass; a known
type is generalised by frame intersection (algorithms 40 to 43) and given
the induced rule `if match(S1), ..., match(Sn) then match` over its
remaining slots (algorithms 44 to 47); a type recalled wrongly gets an
exception `if differs(Path) then no_match` under the rule that fired, on a
slot path where the new case differs from the type and no cornerstone case
does.  No rule is kept that changes the conclusion for a stored
cornerstone case.

Two deviations from the thesis, each needed for its guarantee that a type is
recalled after a few occurrences, are documented where they are made:
classes generalise to their least common ancestor, and calendar fields
(year, month, day, minute) and the start of an event (the tail of the
previous episode) never become conditions by induction.
*/

:- dynamic
    type_/3,                        % Type, Generic, Count
    index_/2,                       % Key, Type
    event_/5,                       % Event, Seconds, Iso, Critical, Kind
    trained_/2,                     % Event, Label
    pending_/5,                     % N, Seconds, Iso, Region, action(Pre, Eff)
    open_state_/2.                  % Binding, Event

:- journal_persistent([ episodic:type_/3, episodic:index_/2, episodic:event_/5,
                        episodic:trained_/2,
                        episodic:pending_/5, episodic:open_state_/2 ]).

		 /*******************************
		 *       DEFAULT POLICIES       *
		 *******************************/

%!  memory_init is det.
%
%   Add the slot `negated` to predicate frames and the default recall
%   policies of section 4.4.1 to the generic frames, if missing.  The
%   default policies are rebuilt at every start and not journaled.

memory_init :-
    journal_suspended(
        ( forall(default_policy(F, Conds), ensure_default(F, Conds)) )).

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

policy_of(F, P) :-
    (   rdr_exists(F)
    ->  P = F
    ;   frame_ancestors(F, As),
        member(P, As), rdr_exists(P)
    ->  true
    ;   existence_error(policy, F)
    ).

		 /*******************************
		 *         BACKGROUND           *
		 *******************************/

%!  memory_background(+Scenario) is det.
%
%   Add a scenario's background: the world's knowledge (world.pl) and an
%   object frame `o_Id` for each object.

memory_background(S) :-
    journal_transaction(
        ( world_add_background(S),
          forall(member(O-_, S.objects), object_frame(O, _))
        )).

object_frame(O, F) :-
    atom_concat(o_, O, F),
    (   frame_exists(F)
    ->  true
    ;   (   world_class(O, C) -> true ; C = O ),
        frame_new(object, F, [name=O, class=C])
    ).

		 /*******************************
		 *     OBSERVATION TO EVENT     *
		 *******************************/

%!  memory_observe(+Iso, +Seconds, +Region, +Atoms, -Result) is det.
%
%   Feed one snapshot.  Result is `none` (nothing changed, or the change
%   is not critical: it is kept as an intermediate action) or
%   event(Event, Critical, Kind): a critical action made Event, where
%   Critical is the class of the critical state that appeared or was
%   resolved (the most significant one) and Kind `appears` or `resolves`.
%   Region is the robot's region, or at(X, Y), its position in the map's
%   coordinates, grounded to the room of the topological map there.  When
%   a map is loaded, a named Region must be one of its rooms.

memory_observe(Iso, Secs, Region0, Atoms, Result) :-
    must_be(atom, Iso),
    must_be(number, Secs),
    must_be(list, Atoms),
    maplist(check_observed, Atoms),
    place(Region0, Region),
    journal_transaction(observe(Iso, Secs, Region, Atoms, Result)).

check_observed(A) :-
    must_be(ground, A),
    (   A = not(P) -> must_be(callable, P) ; must_be(callable, A) ),
    (   atom(A) ; compound(A) ), !.

observe(Iso, Secs, Region, Atoms, Result) :-
    % a snapshot earlier than the intermediate actions held (a new replay
    % into an old memory) starts a new sequence of them
    forall(( pending_(N, S, I, R, X), S > Secs ),
           journal_retract(episodic:pending_(N, S, I, R, X))),
    world_observe(Atoms, Pre, Eff, Change),
    set_region(Region),
    (   Pre == [], Eff == []
    ->  Result = none
    ;   world_critical(Change, critical, _)
    ->  make_event(Iso, Secs, Region, action(Pre, Eff), Change, Result)
    ;   (   aggregate_all(max(N), pending_(N, _, _, _, _), Max0)
        ->  N1 is Max0 + 1
        ;   N1 = 1
        ),
        journal_assert(episodic:pending_(N1, Secs, Iso, Region, action(Pre, Eff))),
        Result = none
    ).

set_region(R) :-
    forall(world:robot_region_(R0), journal_retract(world:robot_region_(R0))),
    journal_assert(world:robot_region_(R)).

% makeEvent (algorithm 20)
make_event(Iso, Secs, Region, Action, change(B0, B1), event(E, Class, Kind)) :-
    findall(N-p(S, I, R), pending_(N, S, I, R, _), Ps0),
    keysort(Ps0, Ps),
    (   Ps = [_-p(S0, _, R0)|_] -> true ; S0 = Secs, R0 = Region ),
    ord_subtract(B1, B0, New),
    ord_subtract(B0, B1, Gone),
    (   New \== [] -> Kind = appears, Changed = New ; Kind = resolves, Changed = Gone ),
    most_significant(Changed, Action, Class-_),
    time_frame(S0, T0),
    time_frame(Secs, T1),
    place(R0, P0), P1 = Region,
    action_frame(Action, A),
    connected_events(Gone, S0, Secs, CEs),
    frame_new(event, E, [ action=A, start_time=T0, end_time=T1,
                          start_location=new(location, [room_name=P0]),
                          end_location=new(location, [room_name=P1]),
                          connected_events=CEs ]),
    journal_assert(episodic:event_(E, Secs, Iso, Class, Kind)),
    forall(member(B, New), journal_assert(episodic:open_state_(B, E))),
    forall(pending_(N, S, I, R, X), journal_retract(episodic:pending_(N, S, I, R, X))).

% The most significant binding (4.4.3.3); equally significant ones first
% come, first served: in the order their atoms appear in the effects.
most_significant(Bindings, action(_, Eff), Best) :-
    map_list_to_pairs(binding_rank(Eff), Bindings, Keyed),
    keysort(Keyed, [_-Best|_]).

binding_rank(Eff, C-A, K-Pos) :-
    critical_priority(C, K),
    (   nth1(Pos, Eff, E), ( E == A ; E = not(A) ) -> true ; Pos = 0 ).

% Places are the rooms of the topological map when one is loaded, else the
% region names of the observations.
place(at(X, Y), Place) :- !,
    (   topo_region_at(X, Y, Id), topo_region(Id, Name)
    ->  Place = Name
    ;   \+ topo_region(_, _)
    ->  existence_error(topological_map, at(X, Y))
    ;   throw(error(existence_error(room_at, at(X, Y)),
                    context(_, "the point is in no room of the map")))
    ).
place(Region, Place) :-
    must_be(atom, Region),
    (   \+ topo_region(_, _)
    ->  Place = Region
    ;   topo_region(_, Region)
    ->  Place = Region
    ;   throw(error(existence_error(room, Region),
                    context(_, "the topological map has no room of that name")))
    ).

time_frame(Secs, T) :-
    stamp_date_time(Secs, date(Y, Mo, D, H, Mi, _, _, _, _), 'UTC'),
    day_of_the_week(date(Y, Mo, D), WD),
    nth1(WD, [monday, tuesday, wednesday, thursday, friday, saturday, sunday], Day),
    part_of_day(H, Part),
    frame_new(time, T, [year=Y, month=Mo, day=D, weekday=Day, hour=H, minute=Mi,
                        part_of_day=Part]).

% The thesis names the parts of the day but not their bounds.
part_of_day(H, morning)   :- H >= 5, H < 12, !.
part_of_day(H, afternoon) :- H >= 12, H < 17, !.
part_of_day(H, evening)   :- H >= 17, H < 21, !.
part_of_day(_, night).

action_frame(action(Pre, Eff), A) :-
    maplist(predicate_spec, Pre, PreSpecs),
    maplist(predicate_spec, Eff, EffSpecs),
    frame_new(action, A, [preconditions=PreSpecs, effects=EffSpecs]).

predicate_spec(L, new(predicate, [name=N, arity=Ar, arguments=Objs, negated=Neg])) :-
    (   L = not(P) -> Neg = true ; P = L, Neg = false ),
    P =.. [N|Args],
    length(Args, Ar),
    maplist(object_frame, Args, Objs).

% The sequence of a critical state: the event that made it appear is a
% connected event of the one that resolves it, with their Allen relation.
connected_events(Gone, Start, End, CEs) :-
    findall(E0, ( member(B, Gone), open_state_(B, E0) ), E0s0),
    sort(E0s0, E0s),
    findall(new(connected_event, [event=E0, temporal_relation=new(temporal_relation, [relation=R])]),
            ( member(E0, E0s),
              event_interval(E0, S0, End0),
              allen_relation(interval(S0, End0), interval(Start, End), R) ),
            CEs),
    forall(( member(B, Gone), open_state_(B, E0) ), journal_retract(episodic:open_state_(B, E0))).

event_interval(E, S, End) :-
    frame_get(E, start_time, T0), time_seconds(T0, S),
    frame_get(E, end_time, T1), time_seconds(T1, End).

time_seconds(T, S) :-
    maplist(slot_of(T), [year, month, day, hour, minute], [Y, Mo, D, H, Mi]),
    date_time_stamp(date(Y, Mo, D, H, Mi, 0, 0, -, -), S).

slot_of(F, Slot, V) :-
    frame_get(F, Slot, V).

%!  memory_event(?Event, ?Seconds, ?Iso, ?Critical, ?Kind) is nondet.
%
%   An event of the memory.

memory_event(E, S, I, C, K) :-
    event_(E, S, I, C, K).

		 /*******************************
		 *       FRAME MATCHING         *
		 *******************************/

%!  frames_match(+Generic, +Instance, -Conclusion, -Path) is det.
%
%   doFramesMatch (algorithm 29): Conclusion (`match` or `no_match`) of the
%   policy of Generic for Instance; Path the rules reached.

frames_match(G, I, Concl, Path) :-
    policy_of(G, P),
    rdr_eval(P, holds(G), I, Concl, Path).

holds(G, I, match(S)) :- !, slot_match(G, I, S).
holds(G, I, differs(Path)) :- !, path_differs(G, I, Path).
holds(G, I, mismatch(S)) :- !, \+ slot_match(G, I, S).
holds(_, _, true).

% doSlotsMatch (algorithm 30) over the values of a slot
slot_match(G, I, S) :-
    catch(frame_values(G, S, GVs), error(existence_error(slot, _), _), fail),
    GVs \== [],
    catch(frame_values(I, S, IVs), error(existence_error(slot, _), _), fail),
    IVs \== [],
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

is_frame(X) :- atom(X), frame_exists(X).

% pairInstances (algorithm 34): frames are compared when their parents are
% the same, a generic made from an instance counting as that instance.
same_kind(G, I) :-
    kind_parent(G, P), kind_parent(I, P), !.

kind_parent(F, P) :-
    (   frame_kind(F, instance)
    ->  frame_parents(F, [P|_])
    ;   frame_origin(F, Orig)
    ->  kind_parent(Orig, P)
    ;   frame_parents(F, [P|_])
    ).

path_differs(G, I, Path) :-
    path_value(G, Path, GV),
    (   path_value(I, Path, IV) -> IV \== GV ; true ).

path_value(F, S/Rest, V) :- !,
    catch(frame_values(F, S, [Sub]), _, fail),
    is_frame(Sub),
    path_value(Sub, Rest, V).
path_value(F, S, V) :-
    catch(frame_values(F, S, [V]), _, fail).

		 /*******************************
		 *      RECALL (ALG. 27)        *
		 *******************************/

%!  memory_recall(+Event, -Recall) is det.
%
%   Recall = recall(Type, Candidates, Matches, Collection): Type is the type
%   recalled (or `none`), Candidates the types the shallow query found,
%   Matches the Type-Path pairs whose policy concluded match in the
%   collection used (semantic, then episodic).

memory_recall(E, recall(Type, Candidates, Matches, Collection)) :-
    nb_setval(explain_event, E),
    query_keys(E, Keys),
    findall(T, ( member(K, Keys), index_(K, T) ), Ts0),
    sort(Ts0, Candidates),
    partition([T]>>( type_(T, _, N), N >= 2 ), Candidates, Semantic, Episodic),
    (   valid_matches(Semantic, E, Ms), Ms \== []
    ->  Collection = semantic
    ;   valid_matches(Episodic, E, Ms), Ms \== []
    ->  Collection = episodic
    ;   Ms = [], Collection = none
    ),
    Matches = Ms,
    (   Ms == [] -> Type = none ; best_match(Ms, Type) ).

valid_matches(Types, E, Ms) :-
    findall(T-Path, ( member(T, Types), type_(T, G, _),
                      frames_match(G, E, match, Path) ), Ms).

% Several valid matches (the thesis leaves handleManyValidMatches open):
% the most specific deciding rule wins, then the type seen most, then the
% oldest.  After the label, every wrong one is specialised.
best_match(Ms, Type) :-
    map_list_to_pairs(match_rank, Ms, Ranked),
    keysort(Ranked, [_-(Type-_)|_]).

match_rank(T-Path, k(NegConds, NegCount, T)) :-
    type_(T, G, Count),
    policy_of(G, P),
    last(Path, Last),
    rdr_rule(P, Last, _, Conds, _),
    length(Conds, NC),
    NegConds is -NC, NegCount is -Count.

% The shallow query's keys: the effects of the critical action, by name,
% arity, sign and the class of their first argument.  A type is indexed
% under its own classes; an observation is looked up under its classes and
% all their ancestors, so that a type generalised to fruit is found for an
% apple.
event_keys(E, Keys) :-
    findall(K, ( effect(E, P), predicate_key(P, K) ), Ks),
    sort(Ks, Keys).

query_keys(E, Keys) :-
    findall(key(N, Ar, Neg, C),
            ( effect(E, P), predicate_key(P, key(N, Ar, Neg, C0)),
              ( C = C0 ; C0 \== none, class_ancestor(C0, C) ) ), Ks),
    sort(Ks, Keys).

effect(E, P) :-
    frame_get(E, action, A),
    frame_get(A, effects, P).

predicate_key(P, key(N, Ar, Neg, Class)) :-
    frame_values(P, name, [N]),
    frame_values(P, arity, [Ar]),
    (   values(P, negated, [Neg]) -> true ; Neg = false ),
    (   values(P, arguments, [[A1|_]]), is_frame(A1), values(A1, class, [Class0])
    ->  Class = Class0
    ;   Class = none
    ).

class_ancestor(C, A) :-
    world:subclass_(C, P),
    ( A = P ; class_ancestor(P, A) ).

index_type(T) :-
    type_(T, G, _),
    forall(index_(K, T), journal_retract(episodic:index_(K, T))),
    event_keys(G, Keys),
    forall(member(K, Keys), journal_assert(episodic:index_(K, T))).

		 /*******************************
		 *           TRAINING           *
		 *******************************/

%!  memory_train(+Event, +Label, +Recall) is det.
%
%   Train from the trainer's Label for Event, given what was recalled:
%   specialise every type that matched wrongly, then make Label a new type
%   or generalise it with Event.

memory_train(E, Label, recall(_, _, Matches, _)) :-
    must_be(atom, E),
    must_be(atom, Label),
    (   event_(E, _, _, _, _)
    ->  true
    ;   existence_error(event, E)
    ),
    (   trained_(E, L0)
    ->  format(string(Msg), "it was labelled ~w already", [L0]),
        throw(error(permission_error(train, labelled_event, E), context(_, Msg)))
    ;   true
    ),
    journal_transaction(
        ( journal_assert(episodic:trained_(E, Label)),
          forall(( member(T-Path, Matches), T \== Label ),
                 specialise(T, E, Path)),
          (   type_(Label, G, N)
          ->  frame_intersection(G, E),
              induce_policy(G, E),
              N1 is N + 1,
              journal_retract(episodic:type_(Label, G, N)),
              journal_assert(episodic:type_(Label, G, N1))
          ;   frame_subclass(E, Label, G),
              journal_assert(episodic:type_(Label, G, 1))
          ),
          index_type(Label)
        )).

%!  memory_types(-Types) is det.
%
%   Types are Type-Count pairs of the event types in memory.

memory_types(Ts) :-
    findall(T-N, type_(T, _, N), Ts0),
    sort(Ts0, Ts).

%!  memory_type(?Type, ?Generic, ?Count) is nondet.
%
%   Type's generic frame and how many labelled occurrences made it.

memory_type(T, G, N) :-
    type_(T, G, N).

% own_policy(+Frame): give Frame a copy of the policy it inherits.
own_policy(F) :-
    (   rdr_exists(F)
    ->  true
    ;   policy_of(F, P),
        rdr_copy(P, F)
    ).

% A type recalled for a case of another type: an exception under the rule
% that fired, on a path where the case differs from the type and no
% cornerstone case of the policy does.
specialise(T, E, Path) :-
    type_(T, G, _),
    last(Path, Last),
    own_policy(G),
    candidate_paths(G, Paths),
    (   member(DP, Paths),
        path_differs(G, E, DP),
        try_rule(G, Last, [differs(DP)], no_match, E)
    ->  true
    ;   true                    % nothing tells them apart: a trainer must
    ).

% Slot paths usable in conditions, most telling first: the end of the
% event (time of day and week, place), then the other slots.
candidate_paths(G, Paths) :-
    findall(P, ( member(S, [end_time, end_location]),
                 path_value_frame(G, S, Sub),
                 frame_own_values(Sub, Leaf, _),
                 \+ calendar(Leaf),
                 P = S/Leaf ), Ps1),
    preferred_order(Ps1, Ps),
    Paths = Ps.

path_value_frame(G, S, Sub) :-
    catch(frame_values(G, S, [Sub]), _, fail),
    is_frame(Sub).

preferred_order(Ps0, Ps) :-
    map_list_to_pairs(path_rank, Ps0, K),
    keysort(K, KS),
    pairs_values(KS, Ps).

path_rank(_/Leaf, R) :-
    (   nth1(R, [weekday, part_of_day, room_name, hour], Leaf) -> true ; R = 99 ).

% Add a rule only if it makes no cornerstone case of the policy conclude
% other than the rule it is the cornerstone of; semidet: fails, leaving the
% policy as it was, if it would.
try_rule(P, Parent, Conds, Concl, Case) :-
    violations(P, Before),
    (   rdr_rule(P, _, Parent, Sorted, Concl), msort(Conds, Sorted)
    ->  New = false
    ;   New = true
    ),
    rdr_add(P, Parent, Conds, Concl, Case, Id),
    violations(P, After),
    (   ord_subset(After, Before)
    ->  true
    ;   New == true
    ->  rdr_remove(P, Id),
        fail
    ;   fail
    ).

violations(P, Vs) :-
    findall(C, ( rdr_cornerstone(P, Id, C), is_frame(C),
                 \+ ( rdr_cornerstone(P, Id2, C), Id2 > Id ),
                 rdr_rule(P, Id, _, _, Expected),
                 frames_match(P, C, Got, _), Got \== Expected ), Vs0),
    sort(Vs0, Vs).

calendar(year).
calendar(month).
calendar(day).
calendar(minute).

		 /*******************************
		 *   INDUCTION (ALG. 40 - 47)   *
		 *******************************/

%!  frame_intersection(+Generic, +Instance) is det.
%
%   frameIntersection (algorithm 40): keep in Generic (and its nested
%   generic frames) only what Instance shares with it.  A class generalises
%   to the least common ancestor of the two (apple and banana to fruit),
%   where the thesis would drop it.

frame_intersection(G, I) :-
    findall(S-Vs, frame_own_values(G, S, Vs), SVs),
    forall(member(S-Vs, SVs), intersect_slot(G, I, S, Vs)).

intersect_slot(G, I, S, GVs) :-
    (   catch(frame_values(I, S, IVs), _, fail), IVs \== []
    ->  (   slot_multivalued(G, S)
        ->  include(item_kept(IVs), GVs, Kept),
            frame_set(G, S, Kept)
        ;   GVs = [GV], IVs = [IV],
            (   intersect_value(S, GV, IV, NV)
            ->  frame_set(G, S, [NV])
            ;   frame_set(G, S, [])
            )
        )
    ;   frame_set(G, S, [])
    ).

% listIntersection (algorithm 42) for a multivalued slot: a frame item is
% kept (generalised) when it can be paired with an item of the same kind
% and name that leaves something after intersection.
item_kept(IVs, GV) :-
    (   is_frame(GV)
    ->  findall(Score-IV, ( member(IV, IVs), is_frame(IV), same_kind(GV, IV),
                            same_name(GV, IV), overlap(GV, IV, Score) ), Scored),
        Scored \== [],
        max_member(_-Best, Scored),
        ensure_generic(GV),
        had_arguments(GV, Had),
        frame_intersection(GV, Best),
        \+ empty_frame(GV),
        (   Had == true -> values(GV, arguments, [_]) ; true )
    ;   memberchk(GV, IVs)
    ).

% A predicate that loses its arguments in the intersection is not the same
% fact any more (on(magazine_1, table) and on(glass_3, floor) share only
% the name): it is dropped rather than kept as on/2 in general.
had_arguments(F, Had) :-
    (   values(F, arguments, [_]) -> Had = true ; Had = false ).

same_name(G, I) :-
    (   values(G, name, [N]) -> values(I, name, [N]) ; true ).

% values(+Frame, +Slot, -Values): [] for a slot the frame does not have.
values(F, S, Vs) :-
    catch(frame_values(F, S, Vs), error(existence_error(slot, _), _), Vs = []).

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
    frame_intersection(GV, IV),
    \+ empty_frame(GV).
intersect_value(S, GV, IV, NV) :-
    is_list(GV), is_list(IV), !,
    length(GV, N), length(IV, N),
    maplist(intersect_element(S), GV, IV, NV).
intersect_value(_, V, V, V).

% Element-wise for ordered lists (predicate arguments): an object that
% differs becomes a generic object frame of their common class.
intersect_element(_, X, X, X) :- !.
intersect_element(_, GV, IV, NV) :-
    is_frame(GV), is_frame(IV),
    (   frame_kind(GV, generic)
    ->  NV = GV
    ;   frame_parents(GV, [P|_]),
        atom_concat(GV, '_g', Base),
        frame_define_unique(Base, P, NV),
        forall(frame_own_values(GV, S, Vs), frame_set(NV, S, Vs))
    ),
    frame_intersection(NV, IV),
    % objects with nothing in common (no name, no class but `thing`) are no
    % common argument: the element, and so the list, has no intersection
    \+ empty_frame(NV),
    \+ values(NV, class, [thing]).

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

%!  induce_policy(+Generic, +Case) is det.
%
%   induceMatchPolicy (algorithm 44, with its rule built after the loop):
%   give Generic and every nested generic frame the rule `if match(S) for
%   every slot S that still has a value then match`, as the last
%   alternative under the default, unless it has it already.  Case is the
%   observation (an instance) that is its cornerstone.

induce_policy(G, Case) :-
    findall(S, ( frame_own_values(G, S, Vs), \+ unconditioned(S), conditionable(Vs) ), Slots),
    forall(( frame_own_values(G, S, Vs), member(V, Vs), is_frame(V),
             frame_kind(V, generic), \+ unconditioned(S) ),
           ( case_part(Case, S, V, Sub) -> induce_policy(V, Sub) ; induce_policy(V, none) )),
    (   Slots == []
    ->  true
    ;   own_policy(G),
        maplist([S, match(S)]>>true, Slots, Conds),
        rdr_root(G, Root),
        (   Case == none
        ->  rdr_add(G, Root, Conds, match, induced, _)
        ;   ignore(try_rule(G, Root, Conds, match, Case))
        )
    ).

% A value is worth a condition unless it is a frame with nothing left to
% condition on (a time frame that kept only its calendar fields).
conditionable(Vs) :-
    \+ ( Vs = [V], is_frame(V), frame_kind(V, generic),
         \+ ( frame_own_values(V, S, _), \+ unconditioned(S) ) ).

case_part(Case, S, V, Sub) :-
    Case \== none,
    catch(frame_values(Case, S, IVs), _, fail),
    member(Sub, IVs), is_frame(Sub), same_kind(V, Sub), !.

% Slots never made conditions by induction: calendar identity and the
% start of the event (the tail of the previous episode), connected events.
unconditioned(S) :- calendar(S).
unconditioned(start_time).
unconditioned(start_location).
unconditioned(connected_events).
unconditioned(other_information).
unconditioned(parameters).

		 /*******************************
		 *     RULES AND EXPLANATIONS   *
		 *******************************/

%!  memory_rules(+Type, -Lines) is det.
%
%   The recall policy of Type and those of the frames nested in it, as
%   Prolog clauses (rdr_clauses/3): Lines of text.
%
%   @error existence_error(event_type, Type)

memory_rules(Type, Lines) :-
    (   type_(Type, G, N)
    ->  true
    ;   existence_error(event_type, Type)
    ),
    nested_generics(G, Gs),
    format(atom(H), '%% Recall policy of ~q (~d labelled occurrences), root first', [Type, N]),
    findall(L, ( member(F, [G|Gs]),
                 policy_of(F, P),
                 policy_lines(F, P, L0),
                 member(L, L0) ), Body),
    Lines = [H|Body].

policy_lines(F, P, Lines) :-
    (   P == F
    ->  format(atom(C), '%  policy of ~q', [F])
    ;   format(atom(C), '%  policy of ~q: inherited from ~q', [F, P])
    ),
    rdr_clauses(P, F, Cl),
    append([''], [C|Cl], Lines).

% The nested generic frames whose policies the conditions of G's policy
% reach (through match(Slot) conditions), depth first.
nested_generics(G, Gs) :-
    policy_of(G, P),
    findall(S, ( rdr_rule(P, _, _, Conds, _), member(match(S), Conds) ), Ss0),
    sort(Ss0, Ss),
    findall(V, ( member(S, Ss), values(G, S, Vs), member(V0, Vs),
                 ( is_list(V0) -> member(V, V0) ; V = V0 ),
                 is_frame(V), frame_kind(V, generic) ), Vs1),
    list_to_set(Vs1, Direct),
    findall(X, ( member(V, Direct), ( X = V ; nested_generics(V, Sub), member(X, Sub) ) ), Xs),
    list_to_set(Xs, Gs).

%!  memory_explain(+Recall, -Lines) is det.
%
%   Why Recall came out as it did: for the recalled type, the chain of
%   rules that fired and, for each condition of the deciding rule, the
%   values that matched.

memory_explain(Recall, Lines) :-
    Recall = recall(_, _, _, _),
    nb_current(explain_event, E), E \== none,
    !,
    setup_call_cleanup(nb_setval(explain_case, E),
                       explain(Recall, Lines),
                       nb_setval(explain_case, none)).
memory_explain(Recall, Lines) :-
    explain(Recall, Lines).

explain(recall(none, Candidates, _, _), [Line]) :-
    !,
    (   Candidates == []
    ->  Line = 'no type shares an effect with this event: a new type'
    ;   format(atom(Line), 'candidates ~q share an effect, but no policy concluded match', [Candidates])
    ).
explain(recall(Type, _, Matches, Coll), [Head|Lines]) :-
    memberchk(Type-Path, Matches),
    type_(Type, G, _),
    policy_of(G, P),
    format(atom(Head), '~q recalled from the ~w collection by the policy of ~q',
           [Type, Coll, P]),
    explain_policy(G, P, Path, '  ', Lines).

% The rules reached, root first, then for the deciding rule each condition
% with the values it compared; frame-valued slots one level down.
explain_policy(G, P, Path, Ind, Lines) :-
    findall(L, ( member(Id, Path), rdr_rule(P, Id, _, Conds, K),
                 rule_text(Id, Conds, K, T), atom_concat(Ind, T, L) ), RuleLines),
    last(Path, Last),
    rdr_rule(P, Last, _, Conds, _),
    findall(L, ( member(C, Conds), condition_lines(G, C, Ind, Ls), member(L, Ls) ), CondLines),
    append(RuleLines, CondLines, Lines).

rule_text(Id, [], K, T) :- !,
    format(atom(T), 'r~w: if true then ~q', [Id, K]).
rule_text(Id, Conds, K, T) :-
    format(atom(T), 'r~w: if ~q then ~q', [Id, Conds, K]).

condition_lines(G, match(S), Ind, [L|Sub]) :- !,
    values(G, S, Vs),
    (   Vs = [V], is_frame(V), frame_kind(V, generic)
    ->  format(atom(L), '~w  ~w: the ~q frame matched by its own policy', [Ind, S, V]),
        (   nb_current(explain_case, Case), values(Case, S, [IV]), is_frame(IV),
            frames_match(V, IV, match, SubPath)
        ->  policy_of(V, SP), atom_concat(Ind, '    ', Ind2),
            findall(X, ( last(SubPath, SL), rdr_rule(SP, SL, _, SC, _),
                         member(match(SS), SC), values(V, SS, SVs),
                         maplist(value_text, SVs, Ts),
                         atomic_list_concat(Ts, ', ', TT),
                         format(atom(X), '~w~w: ~w', [Ind2, SS, TT]) ), Sub)
        ;   Sub = []
        )
    ;   format(atom(L), '~w  ~w matched ~q', [Ind, S, Vs]), Sub = []
    ).
condition_lines(G, differs(Path), Ind, [L]) :- !,
    (   path_value(G, Path, V) -> true ; V = none ),
    format(atom(L), '~w  ~w differs from ~q', [Ind, Path, V]).
condition_lines(_, C, Ind, [L]) :-
    format(atom(L), '~w  ~q held', [Ind, C]).

% A value as a person reads it: a predicate frame as a literal, an object
% by its name or class.
value_text(V, T) :-
    (   is_frame(V), values(V, name, [N]), values(V, arity, [_])
    ->  values(V, arguments, As0),
        ( As0 = [As] -> true ; As = [] ),
        maplist(arg_text, As, ATs),
        ( ATs == [] -> Lit = N ; atomic_list_concat(ATs, ', ', AT), format(atom(Lit), '~w(~w)', [N, AT]) ),
        ( values(V, negated, [true]) -> format(atom(T), 'not ~w', [Lit]) ; T = Lit )
    ;   format(atom(T), '~q', [V])
    ).

arg_text(A, T) :-
    (   is_frame(A), values(A, name, [N]) -> T = N
    ;   is_frame(A), values(A, class, [C]) -> format(atom(T), 'a ~w', [C])
    ;   is_frame(A) -> T = 'anything'
    ;   format(atom(T), '~q', [A])
    ).
