:- module(events,
          [ memory_background/1,        % +Scenario
            memory_observe/5,           % +Iso, +Seconds, +Region, +Atoms, -Result
            memory_event/5,             % ?Event, ?Seconds, ?Iso, ?Critical, ?Kind
            event_intermediate/2,       % ?Event, ?Actions
            event_objects/2,            % +Event, -Objects
            event_about/2,              % ?Object, ?Event
            event_about_on/3,           % ?Object, ?Day, ?Event
            event_at/2,                 % ?Room, ?Event
            event_at_on/3,              % ?Room, ?Day, ?Event
            event_on_day/2,             % ?Day, ?Event
            event_day/2,                % +Event, -Day
            seconds_day/2,              % ?Seconds, ?Day
            event_days/2,               % -First, -Last
            events_made/1,              % -Count
            event_link/3,               % ?Earlier, ?Later, ?Relation
            event_literal/2,            % ?Literal, ?Event
            event_literal_on/3,         % ?Literal, ?Day, ?Event
            event_literal_count/2,      % +Literal, -Count
            event_when/3,               % +Seconds, -Weekday, -PartOfDay
            literal_object/2,           % +Literal, -Object
            events_index_ensure/0,
            events_index_reset/0,
            event_suppose/2,            % +Supposed, :Goal
            events_forget/2,            % +Event, +How
            object_frame/2,             % +Object, -Frame
            memory_place/2              % +Region, -Place
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).
:- use_module(library(pairs)).
:- use_module(journal).
:- use_module(scenario, [observed_atom/1]).
:- use_module(frames).
:- use_module(ontology).
:- use_module(world).
:- use_module(topo).
:- use_module(matching, [predicate_parts/3, predicate_sign/2, slot_values/3,
                         matching_memo_added/1, matching_memo_keep/1]).

:- meta_predicate event_suppose(+, 1).

/** <module> From observations to events (algorithms 15 to 20)

A snapshot is applied to the world (world.pl); the difference is an
action.  checkIsCritical decides whether it makes an event.  A critical
action becomes an event frame (makeEvent, algorithm 20): its action, with
its preconditions and effects as predicate frames whose arguments are
object frames, the start and end time and location, and the connected
events of the same critical state with their Allen relation.

The event's action is the *critical part* of the change: the literals that
mention an object whose critical state appeared or was resolved (the
primary argument of each binding's atom, primary_argument/2).  Whatever
else changed in the same snapshot (a remote put on a shelf as a glass
breaks) is, like the non-critical actions since the last event, an
intermediate action of the event, kept as plain literals
(event_intermediate/2) and never matched or generalised, so clutter can
neither make nor hide a type.

A robot keeps its episodes for months, so they are stored small: an event
is one fact, and its frame is *computed* from it (frames:computed_frame/3),
as are its time frames (one a minute: `time_2026_3_2_8_40`), its location
frames (`location_kitchen`) and its connected events
(`connected:event_3:meets`, whose relation is `relation:meets`).  Action
and predicate frames are stored once and shared by every event with the
same critical action or literal.  Frames an event refers to are never
changed (a type's frames are generic copies), so sharing them changes no
match.
*/

:- dynamic
    event_/6,                       % Event, Seconds, Iso, Critical, Kind, Frame
    case_/3,                        % Event, Seconds, Frame: kept as a case only
    last_event_/1,                  % N of the last event_N
    intermediate_/2,                % Event, [Seconds-Effects]
    pending_/4,                     % N, Seconds, Region, Effects
    open_state_/2.                  % Binding, Event

:- journal_persistent([ events:event_/6, events:case_/3, events:last_event_/1,
                        events:intermediate_/2,
                        events:pending_/4, events:open_state_/2 ]).

% The indexes (see INDEXES): computed from the facts above, not stored;
% made on first use (events_index_ensure/0) and from then on kept inside
% the transactions that change the events, so that a transaction undone
% undoes them too.
:- dynamic
    indexed_/0,                     % the indexes are made
    about_/3,                       % Object, Day, Event
    at_/3,                          % Room, Day, Event (its start and end place)
    day_/2,                         % Day (Seconds // 86400), Event
    days_/2,                        % First, Last: the days of the events
    link_/3,                        % Earlier, Later, Relation
    literal_/4,                     % Key, Day, Event, Literal of the critical action
    literal_count_/3,               % Key, Literal, how many events have it
    pred_literal_/2.                % Predicate frame, its literal

		 /*******************************
		 *         BACKGROUND           *
		 *******************************/

%!  memory_background(+Scenario) is det.
%
%   Add a scenario's background (as read by scenario_read/2): the world's
%   knowledge (world.pl) and an object frame for each object.

memory_background(S) :-
    journal_transaction(
        ( world_add_background(S),
          forall(member(O-_, S.objects), object_frame(O, _))
        )).

%!  object_frame(+Object, -Frame) is det.
%
%   The object frame `o_Object` of a named object, made on first use with
%   its name and class (the object itself when the world does not know
%   its class).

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
%   Feed one snapshot, as one transaction.  Result is `none` (nothing
%   changed, or the change is not critical: it is kept as an intermediate
%   action) or event(Event, Critical, Kind): a critical action made Event,
%   where Critical is the class of the critical state that appeared or was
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
    (   observed_atom(A)
    ->  true
    ;   must_be(ground, A),
        type_error(observed_atom, A)
    ).

observe(Iso, Secs, Region, Atoms, Result) :-
    % a snapshot earlier than the intermediate actions held (a new replay
    % into an old memory) starts a new sequence of them
    forall(( pending_(N, S, R, X), S > Secs ),
           journal_retract(events:pending_(N, S, R, X))),
    world_observe(Atoms, Pre, Eff, Change),
    world_set_robot_region(Region),
    (   Pre == [], Eff == []
    ->  Result = none
    ;   world_critical(Change, critical, _)
    ->  make_event(Iso, Secs, Region, action(Pre, Eff), Change, Result)
    ;   add_pending(Secs, Region, Eff),
        Result = none
    ).

% An action is kept by its effects: its preconditions are their opposites.
add_pending(Secs, Region, Eff) :-
    (   aggregate_all(max(N), pending_(N, _, _, _), Max0)
    ->  N1 is Max0 + 1
    ;   N1 = 1
    ),
    journal_assert(events:pending_(N1, Secs, Region, Eff)).

opposite(not(P), P) :- !.
opposite(P, not(P)).

% makeEvent (algorithm 20)
make_event(Iso, Secs, Region, Action, change(B0, B1), event(E, Class, Kind)) :-
    findall(N-p(S, R, X), pending_(N, S, R, X), Ps0),
    keysort(Ps0, Ps),
    (   Ps = [_-p(S0, R0, _)|_] -> true ; S0 = Secs, R0 = Region ),
    ord_subtract(B1, B0, New),
    ord_subtract(B0, B1, Gone),
    (   New \== [] -> Kind = appears, Changed = New ; Kind = resolves, Changed = Gone ),
    most_significant(Changed, Action, Class-_),
    ord_union(New, Gone, AllChanged),
    critical_part(AllChanged, Action, Critical, Rest),
    action_frame(Critical, A),
    connected_events(Gone, S0, Secs, CEs),
    new_event_name(E),
    time_frame(S0, T0), time_frame(Secs, T1),
    location_frame(R0, L0), location_frame(Region, L1),
    journal_assert(events:event_(E, Secs, Iso, Class, Kind, frame(A, T0, T1, L0, L1, CEs))),
    frames_computed_new(E),
    findall(S-X, member(_-p(S, _, X), Ps), Before),
    (   Rest = action(_, [])
    ->  Inter = Before
    ;   Rest = action(_, REff),
        append(Before, [Secs-REff], Inter)
    ),
    (   Inter == [] -> true ; journal_assert(events:intermediate_(E, Inter)) ),
    (   indexed_ -> index_event(E, true) ; true ),
    forall(member(B, New), journal_assert(events:open_state_(B, E))),
    forall(pending_(N, S, R, X), journal_retract(events:pending_(N, S, R, X))).

% The most significant binding (4.4.3.3); equally significant ones first
% come, first served: in the order their atoms appear in the effects.
most_significant(Bindings, action(_, Eff), Best) :-
    map_list_to_pairs(binding_rank(Eff), Bindings, Keyed),
    keysort(Keyed, [_-Best|_]).

binding_rank(Eff, C-A, K-Pos) :-
    critical_priority(C, K),
    (   nth1(Pos, Eff, E), ( E == A ; E = not(A) ) -> true ; Pos = 0 ).

% critical_part(+Bindings, +Action, -Critical, -Rest): the literals of
% Action about the objects of the changed critical bindings (the primary
% argument of each binding's atom; an atom without arguments stands for
% itself), and the others.  A state changed only by literals about other
% objects (a door left open is resolved when its owner comes home) keeps
% the whole change as its action.
critical_part(Bindings, action(Pre, Eff), Critical, Rest) :-
    findall(O, ( member(_-A, Bindings), binding_object(A, O) ), Os0),
    sort(Os0, Os),
    partition(critical_literal(Os), Pre, CPre, RPre),
    partition(critical_literal(Os), Eff, CEff, REff),
    (   CEff == []
    ->  Critical = action(Pre, Eff), Rest = action([], [])
    ;   Critical = action(CPre, CEff), Rest = action(RPre, REff)
    ).

binding_object(A, O) :-
    functor(A, N, Ar),
    world_primary_argument(N/Ar, I),
    (   I =:= 0 -> O = atom(A) ; arg(I, A, O) ).

critical_literal(Os, L) :-
    (   L = not(P) -> true ; P = L ),
    (   memberchk(atom(P), Os)
    ->  true
    ;   compound(P),
        P =.. [_|Args],
        member(X, Args), memberchk(X, Os)
    ->  true
    ).

%!  memory_place(+Region, -Place) is det.
%
%   The place a snapshot's Region names: Region itself, or the room of the
%   loaded topological map at at(X, Y) (the map's coordinates).  Places
%   are the rooms of the topological map when one is loaded, else the
%   region names of the observations.
%
%   @error existence_error(topological_map, at(X, Y)) with no map loaded
%   @error existence_error(room_at, at(X, Y)) for a point in no room
%   @error existence_error(room, Region) for a name the map does not have

memory_place(Region, Place) :-
    place(Region, Place).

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

new_event_name(E) :-
    (   last_event_(N0)
    ->  journal_retract(events:last_event_(N0))
    ;   N0 = 0
    ),
    next_event(N0, N, E),
    journal_assert(events:last_event_(N)).

next_event(N0, N, E) :-
    N1 is N0 + 1,
    atom_concat(event_, N1, E1),
    (   frame_exists(E1)
    ->  next_event(N1, N, E)
    ;   N = N1, E = E1
    ).

		 /*******************************
		 *        COMPUTED FRAMES       *
		 *******************************/

:- multifile frames:computed_frame/3.

frames:computed_frame(F, Generic, SlotValues) :-
    computed(F, Generic, SlotValues).

computed(E, event, [ action=A, start_time=T0, end_time=T1,
                     start_location=L0, end_location=L1 | CEs ]) :-
    (   event_(E, _, _, _, _, frame(A, T0, T1, L0, L1, CEs0))
    ->  true
    ;   case_(E, _, frame(A, T0, T1, L0, L1, CEs0))
    ),
    connected_values(CEs0, CEs).
computed(T, time, [ year=Y, month=Mo, day=D, weekday=Day, hour=H,
                    minute=Mi, part_of_day=Part ]) :-
    sub_atom(T, 0, _, _, time_),
    atomic_list_concat([time|Parts], '_', T),
    length(Parts, 5),
    catch(maplist(atom_number, Parts, [Y, Mo, D, H, Mi]), _, fail),
    maplist(integer, [Y, Mo, D, H, Mi]),
    between(1, 12, Mo), between(1, 31, D), between(0, 23, H), between(0, 59, Mi),
    day_of_the_week(date(Y, Mo, D), WD),
    nth1(WD, [monday, tuesday, wednesday, thursday, friday, saturday, sunday], Day),
    part_of_day(H, Part).
computed(L, location, [room_name=Room]) :-
    atom_concat(location_, Room, L),
    Room \== ''.
computed(C, connected_event, [event=E, temporal_relation=R]) :-
    sub_atom(C, 0, _, _, 'connected:'),
    atomic_list_concat([connected, E, Rel], ':', C),
    ( event_(E, _, _, _, _, _) -> true ; case_(E, _, _) ),
    atom_concat('relation:', Rel, R).
computed(R, temporal_relation, [relation=Rel]) :-
    atom_concat('relation:', Rel, R),
    allen(Rel).

connected_values([], []).
connected_values([CE|CEs], [connected_events=CE|Vs]) :-
    connected_values(CEs, Vs).

allen(R) :-
    memberchk(R, [ precedes, meets, overlaps, finished_by, contains, starts, equals,
                   started_by, during, finishes, overlapped_by, met_by, preceded_by ]).

time_frame(Secs, T) :-
    stamp_date_time(Secs, date(Y, Mo, D, H, Mi, _, _, _, _), 'UTC'),
    format(atom(T), 'time_~d_~d_~d_~d_~d', [Y, Mo, D, H, Mi]).

location_frame(Room, L) :-
    atom_concat(location_, Room, L).

% The thesis names the parts of the day but not their bounds.
part_of_day(H, morning)   :- H >= 5, H < 12, !.
part_of_day(H, afternoon) :- H >= 12, H < 17, !.
part_of_day(H, evening)   :- H >= 17, H < 21, !.
part_of_day(_, night).

action_frame(action(Pre, Eff), A) :-
    variant_sha1(action(Pre, Eff), Hash),
    sub_atom(Hash, 0, 16, _, Short),
    atom_concat(action_, Short, A),
    (   frame_exists(A)
    ->  true
    ;   maplist(predicate_frame, Pre, Ps),
        maplist(predicate_frame, Eff, Es),
        frame_new(action, A, [preconditions=Ps, effects=Es])
    ).

predicate_frame(L, F) :-
    format(atom(F), 'predicate:~q', [L]),
    (   frame_exists(F)
    ->  true
    ;   (   L = not(P) -> Neg = true ; P = L, Neg = false ),
        P =.. [N|Args],
        length(Args, Ar),
        maplist(object_frame, Args, Objs),
        frame_new(predicate, F, [name=N, arity=Ar, arguments=Objs, negated=Neg])
    ).

% The sequence of a critical state: the event that made it appear is a
% connected event of the one that resolves it, with their Allen relation.
connected_events(Gone, Start, End, CEs) :-
    findall(E0, ( member(B, Gone), open_state_(B, E0) ), E0s0),
    sort(E0s0, E0s),
    findall(CE, ( member(E0, E0s),
                  event_interval(E0, S0, End0),
                  allen_relation(interval(S0, End0), interval(Start, End), R),
                  atomic_list_concat([connected, E0, R], ':', CE) ),
            CEs),
    forall(( member(B, Gone), open_state_(B, E0) ),
           journal_retract(events:open_state_(B, E0))).

event_interval(E, S, End) :-
    event_(E, End, _, _, _, frame(_, T0, _, _, _, _)),
    time_seconds(T0, S).

time_seconds(T, S) :-
    maplist(slot_of(T), [year, month, day, hour, minute], [Y, Mo, D, H, Mi]),
    date_time_stamp(date(Y, Mo, D, H, Mi, 0, 0, -, -), S).

slot_of(F, Slot, V) :-
    frame_get(F, Slot, V).

		 /*******************************
		 *          THE EVENTS          *
		 *******************************/

%!  memory_event(?Event, ?Seconds, ?Iso, ?Critical, ?Kind) is nondet.
%
%   An event of the memory: its end time in seconds and as written, the
%   class of the critical state that made it and whether it appeared or
%   was resolved.

memory_event(E, S, I, C, K) :-
    event_(E, S, I, C, K, _).

%!  event_intermediate(?Event, ?Actions) is nondet.
%
%   The intermediate actions of Event, oldest first, each
%   action(Seconds, Preconditions, Effects) with literals as observed: the
%   non-critical actions since the previous event and the non-critical
%   part of the event's own snapshot.  [] when there are none.

event_intermediate(E, As) :-
    event_(E, _, _, _, _, _),
    (   intermediate_(E, Xs) -> true ; Xs = [] ),
    findall(action(S, Pre, Eff),
            ( member(S-Eff, Xs), maplist(opposite, Eff, Pre0), sort(Pre0, Pre) ),
            As).

%!  event_objects(+Event, -Objects) is det.
%
%   The objects that are arguments of a literal of Event's action or of
%   its intermediate actions, sorted.

event_objects(E, Os) :-
    events_index_ensure,
    findall(O, about_(O, _, E), Os0),
    sort(Os0, Os).

		 /*******************************
		 *           INDEXES            *
		 *******************************/

/* Every event is indexed when it is made, in its transaction, so that a
   question about the episodes looks up what it names instead of walking
   them all (episodes.pl): by the objects it involves, its places, its day,
   the literals of its action's effects, and the links of its sequence.
   The indexes are not stored (an event's objects alone are a dozen
   facts with clutter, more to load than to compute): they are made from
   the events when they are first asked for after a memory is opened
   (events_index_ensure/0; 0.3 s for 10,000 events), so that opening a
   memory to observe does not wait for them.
   An object's and a place's entries name the day too, so that a question
   about the latest episodes walks back from the last day and stops when
   it has enough (SWI-Prolog indexes the two arguments together).
*/

%!  event_about(?Object, ?Event) is nondet.
%
%   Object is an argument of a literal of Event's action or of its
%   intermediate actions.

event_about(O, E) :-
    event_about_on(O, _, E).

%!  event_about_on(?Object, ?Day, ?Event) is nondet.
%
%   As event_about/2, for an Event that ended on Day (event_on_day/2).

event_about_on(O, D, E) :-
    events_index_ensure,
    about_(O, D, E).

%!  event_at(?Room, ?Event) is nondet.
%
%   Event started or ended in Room (the robot's place then).

event_at(R, E) :-
    event_at_on(R, _, E).

%!  event_at_on(?Room, ?Day, ?Event) is nondet.
%
%   As event_at/2, for an Event that ended on Day (event_on_day/2).

event_at_on(R, D, E) :-
    events_index_ensure,
    at_(R, D, E).

%!  event_on_day(?Day, ?Event) is nondet.
%
%   Event ended on Day, a day number: its end time in seconds (local time
%   read as UTC) divided by 86400, rounded down.

event_on_day(D, E) :-
    events_index_ensure,
    day_(D, E).

%!  event_day(+Event, -Day) is semidet.
%
%   The day (as event_on_day/2) Event ended on; fails for no event.

event_day(E, D) :-
    (   event_(E, Secs, _, _, _, _) -> true ; case_(E, Secs, _) ),
    seconds_day(Secs, D).

%!  seconds_day(+Seconds, -Day) is det.
%!  seconds_day(-Seconds, +Day) is det.
%
%   Day is the day number of a time in seconds (local time read as UTC):
%   Seconds divided by 86400, rounded down; given Day, Seconds is its
%   first second.

seconds_day(Secs, D) :-
    (   number(Secs)
    ->  D is floor(Secs / 86400)
    ;   must_be(integer, D),
        Secs is D * 86400
    ).

%!  event_days(-First, -Last) is semidet.
%
%   The days (as event_on_day/2) of the first and the last event the
%   memory made; a forgotten event does not narrow them.  Fails when no
%   event was made.

event_days(F, L) :-
    events_index_ensure,
    days_(F, L).

%!  events_made(-Count) is det.
%
%   How many events the memory has made, those forgotten since included:
%   the number of the last one (event_N).

events_made(N) :-
    (   last_event_(N0) -> N = N0 ; N = 0 ).

%!  event_link(?Earlier, ?Later, ?Relation) is nondet.
%
%   Earlier is a connected event of Later, with their Allen Relation: the
%   event that made a critical state appear and the one that resolved it.

event_link(A, B, R) :-
    events_index_ensure,
    link_(A, B, R).

%!  event_literal(?Literal, ?Event) is nondet.
%
%   Literal (an atom as observed, or not(Atom)) is an effect of Event's
%   action.

event_literal(L, E) :-
    event_literal_on(L, _, E).

% A literal's entries are keyed by its hash: a literal is a compound,
% which SWI-Prolog indexes by its functor only (the entries of every
% on/2 literal would be one chain).
literal_key(L, K) :-
    term_hash(L, K).

%!  event_literal_on(?Literal, ?Day, ?Event) is nondet.
%
%   As event_literal/2, for an Event that ended on Day (event_on_day/2).

event_literal_on(L, D, E) :-
    events_index_ensure,
    (   ground(L)
    ->  literal_key(L, K), literal_(K, D, E, L)
    ;   literal_(_, D, E, L)
    ).

%!  event_literal_count(+Literal, -Count) is det.
%
%   How many events have Literal as an effect (event_literal/2), without
%   walking them.

event_literal_count(L, N) :-
    events_index_ensure,
    literal_key(L, K),
    (   literal_count_(K, L, N0) -> N = N0 ; N = 0 ).

count_literal(L, Step) :-
    literal_key(L, K),
    (   retract(literal_count_(K, L, N0)) -> true ; N0 = 0 ),
    N is N0 + Step,
    (   N > 0 -> assertz(literal_count_(K, L, N)) ; true ).

%!  event_when(+Seconds, -Weekday, -PartOfDay) is det.
%
%   The weekday and part of the day of a time in seconds (local time read
%   as UTC, as events keep it), as an event's time frame names them.

event_when(Secs, Day, Part) :-
    must_be(number, Secs),
    seconds_day(Secs, D),
    WD is (D + 3) mod 7,                      % day 0, 1 January 1970, was a Thursday
    nth0(WD, [monday, tuesday, wednesday, thursday, friday, saturday, sunday], Day0),
    H is floor(Secs / 3600) mod 24,
    part_of_day(H, Part0),
    Day = Day0, Part = Part0.

%!  event_suppose(+Supposed, :Goal) is semidet.
%
%   Call Goal(Event) once on an event made from Supposed, a partial event
%   supposed(Seconds, Place, Effects): its action has the literals Effects
%   (atoms as observed, not(Atom) for one that stopped holding) and, as
%   an observed action, their opposites as preconditions; its time is
%   Seconds (or `none`: no time frame) and its place Place (or `none`).
%   The event and the frames made for it are undone when Goal returns,
%   nothing is written to the store, and what was cached before stays
%   valid (journal_hypothetical/1): a cue can be recalled like an event
%   without becoming one.  What matching found about stored frames on the
%   way is kept (matching_memo_keep/1), so that the next cue does not
%   match them again.  Goal's bindings are kept.

event_suppose(supposed(Secs, Place, Effs), Goal) :-
    must_be(list, Effs),
    maplist(check_observed, Effs),
    (   Secs == none -> true ; must_be(number, Secs) ),
    (   Place == none -> true ; must_be(atom, Place) ),
    journal_hypothetical(suppose(Secs, Place, Effs, Goal, Memo)),
    matching_memo_keep(Memo).

suppose(Secs, Place, Effs, Goal, Memo) :-
    maplist(opposite, Effs, Pre),
    action_frame(action(Pre, Effs), A),
    (   Secs == none -> T = none, S = 0 ; time_frame(Secs, T), S = Secs ),
    (   Place == none -> L = none ; location_frame(Place, L) ),
    new_event_name(E),
    journal_assert(events:event_(E, S, none, none, appears, frame(A, T, T, L, L, []))),
    frames_computed_new(E),
    once(call(Goal, E)),
    matching_memo_added(Memo).

%!  events_index_ensure is det.
%
%   Make the indexes from the events unless they are made (nothing is
%   written).  Every predicate of the indexes calls it.

events_index_ensure :-
    (   indexed_
    ->  true
    ;   events_index_reset,
        forall(event_(E, _, _, _, _, _), index_event(E, false)),
        findall(L, literal_(_, _, _, L), Ls0),
        msort(Ls0, Ls),
        clumped(Ls, Counts),
        forall(member(L-N, Counts), ( literal_key(L, K), assertz(literal_count_(K, L, N)) )),
        (   aggregate_all(min(D), day_(D, _), First), aggregate_all(max(D), day_(D, _), Last)
        ->  assertz(days_(First, Last))
        ;   true
        ),
        assertz(indexed_)
    ).

%!  events_index_reset is det.
%
%   Drop the indexes (a memory is closed or opened: they are made again
%   when next asked for).

events_index_reset :-
    retractall(indexed_),
    retractall(literal_(_, _, _, _)), retractall(literal_count_(_, _, _)),
    retractall(pred_literal_(_, _)),
    retractall(about_(_, _, _)),
    retractall(at_(_, _, _)), retractall(day_(_, _)), retractall(days_(_, _)),
    retractall(link_(_, _, _)).

% index_event(+Event, +Count): Count is false while every event is
% indexed at once (the counts and the span of days are made after them: a
% fact retracted and asserted again for every event would leave a trail
% of erased clauses that every later update walks).
index_event(E, Count) :-
    event_(E, Secs, _, _, _, frame(A, _, _, L0, L1, CEs)),
    findall(L, ( frame_get(A, effects, P), predicate_literal(P, L) ), Ls0),
    sort(Ls0, Ls),
    seconds_day(Secs, Day),
    forall(member(L, Ls), ( literal_key(L, K), assertz(literal_(K, Day, E, L)),
                            ( Count == true -> count_literal(L, 1) ; true ) )),
    % the preconditions are the effects' opposites: they add no object
    findall(O, ( ( member(L, Ls)
                 ; intermediate_(E, Xs), member(_-Eff, Xs), member(L, Eff)
                 ),
                 literal_object(L, O) ), Os0),
    sort(Os0, Os),
    forall(member(O, Os), assertz(about_(O, Day, E))),
    findall(R, ( member(Loc, [L0, L1]), atom_concat(location_, R, Loc) ), Rs0),
    sort(Rs0, Rs),
    forall(member(R, Rs), assertz(at_(R, Day, E))),
    assertz(day_(Day, E)),
    (   Count == false
    ->  true                        % the span is made after every event
    ;   days_(F0, L0d)
    ->  F is min(F0, Day), Ld is max(L0d, Day),
        (   F-Ld == F0-L0d
        ->  true
        ;   retract(days_(F0, L0d)),
            assertz(days_(F, Ld))
        )
    ;   assertz(days_(Day, Day))
    ),
    forall(( member(CE, CEs), atomic_list_concat([connected, E0, Rel], ':', CE) ),
           assertz(link_(E0, E, Rel))).

% the literal a predicate frame was made from (predicate_frame/2); a
% predicate frame never changes, so its literal is kept (pred_literal_)
predicate_literal(P, L) :-
    (   pred_literal_(P, L0)
    ->  L = L0
    ;   frame_literal(P, L0),
        assertz(pred_literal_(P, L0)),
        L = L0
    ).

frame_literal(P, L) :-
    (   predicate_parts(P, N, Args0)
    ->  Args = Args0
    ;   slot_values(P, name, [N]), Args = []         % no arguments
    ),
    maplist(argument_name, Args, Names),
    Atom =.. [N|Names],
    (   predicate_sign(P, true) -> L = not(Atom) ; L = Atom ).

argument_name(F, N) :-
    (   atom(F), frame_exists(F), frame_slot_values(F, name, [N0]) -> N = N0 ; N = F ).

%!  literal_object(+Literal, -Object) is nondet.
%
%   Object is an atom argument of Literal (an atom as observed, or
%   not(Atom)).

literal_object(L, O) :-
    (   L = not(P) -> true ; P = L ),
    compound(P),
    P =.. [_|Args],
    member(O, Args),
    atom(O).

unindex_event(E) :-
    forall(literal_(K, D, E, L), ( retract(literal_(K, D, E, L)), count_literal(L, -1) )),
    forall(about_(O, D, E), retract(about_(O, D, E))),
    forall(at_(R, D, E), retract(at_(R, D, E))),
    forall(day_(D, E), retract(day_(D, E))),
    forall(link_(E, B, R), retract(link_(E, B, R))),
    forall(link_(A, E, R), retract(link_(A, E, R))).

%!  events_forget(+Event, +How) is det.
%
%   Remove Event from the episodes: its event and intermediate-action
%   facts and any open critical state it made.  How is `keep_case` to keep
%   its frame as a case (for a cornerstone of a policy: memory_forget_before/2)
%   or `purge` to keep nothing (what frames.pl cached about its frame is
%   dropped).

events_forget(E, How) :-
    must_be(atom, E),
    must_be(oneof([keep_case, purge]), How),
    journal_transaction(
        ( forall(event_(E, S, I, C, K, F),
                 ( journal_retract(events:event_(E, S, I, C, K, F)),
                   (   How == keep_case
                   ->  journal_assert(events:case_(E, S, F))
                   ;   true
                   ) )),
          (   How == purge
          ->  forall(case_(E, S, F), journal_retract(events:case_(E, S, F)))
          ;   true
          ),
          unindex_event(E),
          forall(intermediate_(E, X), journal_retract(events:intermediate_(E, X))),
          forall(open_state_(B, E), journal_retract(events:open_state_(B, E)))
        )),
    (   How == purge
    ->  frames_cache_reset          % its computed frame is gone
    ;   true
    ).
