:- module(episodes,
          [ episode/2,                  % ?Episode, -Record
            episode_type/2,             % ?Episode, ?Type
            episode_query/2,            % +Query, -Episode
            episodes/2,                 % +Query, -Episodes
            episode_records/2,          % +Query, -Records
            episode_next/2,             % +Episode, -Next
            episode_previous/2,         % +Episode, -Previous
            episode_sequence/2,         % +Episode, -Episodes
            episodes_retrieve/3,        % +Cue, +Options, -Matches
            episode_expect/2,           % +Episode, -Expectation
            episode_expect/3            % +Episode, +Options, -Expectation
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(library(ordsets)).
:- use_module(library(yall)).
:- use_module(frames, [frame_isa/2, frame_get/3]).
:- use_module(scenario, [time_stamp/2]).
:- use_module(world, [world_critical_isa/2, world_class/2, world_region/1]).
:- use_module(events).
:- use_module(topo, [topo_region/2]).
:- use_module(recall, [event_type/3, memory_recall/2, recall_parts/6]).
:- use_module(policies, [policies_compile_all/0]).
:- use_module(episodic, [memory_label/2, memory_recalled/2, memory_episode_type/2,
                         memory_typed_on/3]).

/** <module> Asking the memory about its episodes

An *episode* is an event the memory made and keeps (events.pl).  Its
*type* is the trainer's label when it has one, else the type recalled
for it when it was made (memory_recalled/2); an episode recalled as no
type and never labelled has none.

Three kinds of question:

  - **Queries** (episodes/2, episode_query/2): the episodes that pass
    every filter of a query, ordered by time.  A query walks the days of
    its time range in its order, oldest or newest first, and stops when
    it has found offset + limit episodes; on each day it looks up the
    index of the most selective filter given (an object, a type, a place,
    in that order; else the day's episodes) and tests the other filters
    on what it finds.  A sequence is looked up whole.
  - **Retrieval by cue** (episodes_retrieve/3): the episodes most like a
    partial event, ranked, each with its match explained slot by slot.
  - **Expectations** (episode_expect/2): what usually followed the past
    episodes of an episode's type.

A query is a list of filters and options:

  | type(T)          | of event type T or a type below it (its generic frame below T's) |
  | since(Time)      | ended at or after Time (ISO 8601 local time, or a date YYYY-MM-DD) |
  | until(Time)      | ended before Time |
  | weekday(D)       | ended on weekday D (monday ... sunday) |
  | part_of_day(P)   | ended in part P (morning, afternoon, evening, night: events.pl) |
  | where(Place)     | started or ended in room Place, or at(X, Y), the room at a point of the map |
  | about(O)         | O is an argument of a literal of its action or intermediate actions |
  | critical(C)      | made by a critical state of class C or a class below it |
  | kind(K)          | the critical state `appears` or `resolves` |
  | sequence(E)      | in the sequence of episode E (linked through connected events) |
  | order(O)         | `asc` (oldest first, the default) or `desc` |
  | limit(N), offset(N) | at most N episodes, after skipping the first N |

```
?- episodes([type(jack_visits_monday_morning), since('2026-02-01'), order(desc), limit(1)], Es).
?- episode_query([about(mia), where(kitchen)], E), episode(E, R).
```
*/

		 /*******************************
		 *           EPISODES           *
		 *******************************/

%!  episode(?Episode, -Record) is nondet.
%
%   Record is the dict `episode{}` of an episode: `id`, `time` (ISO 8601
%   as observed), `seconds`, `type`, `label` and `recalled` (`none` when
%   there is none), `critical` (the class of its critical state), `kind`
%   (`appears` or `resolves`), `place` and `start_place`, `weekday`,
%   `part_of_day`, `effects` (the literals of its action's effects),
%   `objects` (as event_objects/2) and `connected` (Episode-Relation pairs
%   of its connected events).

episode(E, R) :-
    memory_event(E, Secs, Iso, C, K),
    episode_record(E, Secs, Iso, C, K, R).

episode_record(E, Secs, Iso, C, K, R) :-
    (   memory_label(E, L) -> true ; L = none ),
    (   memory_recalled(E, Rc) -> true ; Rc = none ),
    (   memory_episode_type(E, T0) -> T = T0 ; T = none ),
    event_when(Secs, Day, Part),
    findall(X, event_literal(X, E), Effs),
    event_objects(E, Os),
    findall(E0-Rel, event_link(E0, E, Rel), CEs),
    places(E, Start, End),
    R = episode{id:E, time:Iso, seconds:Secs, type:T, label:L, recalled:Rc,
                critical:C, kind:K, place:End, start_place:Start,
                weekday:Day, part_of_day:Part, effects:Effs, objects:Os,
                connected:CEs}.

places(E, Start, End) :-
    (   frame_get(E, start_location, L0), frame_get(L0, room_name, S0) -> Start = S0 ; Start = none ),
    (   frame_get(E, end_location, L1), frame_get(L1, room_name, S1) -> End = S1 ; End = none ).

%!  episode_type(?Episode, ?Type) is nondet.
%
%   Type is the type of Episode: its label, else the type recalled for it
%   when it was made.

episode_type(E, T) :-
    memory_episode_type(E, T).

		 /*******************************
		 *            QUERIES           *
		 *******************************/

%!  episodes(+Query, -Episodes) is det.
%
%   Episodes are the episodes that pass every filter of Query, in its
%   order, after its offset and up to its limit (see the module
%   documentation).
%
%   @error domain_error(episode_query, X) for an X that is no filter or option
%   @error existence_error(event_type, T) for a type(T) the memory does not have
%   @error existence_error(episode, E) for a sequence(E) of no episode
%   @error existence_error(place, P) for a where(P) that names no room
%   of the map, no region of the background and no episode's place
%   @error domain_error(iso_8601_time, T) for a time that is not one

episodes(Query, Es) :-
    query_plan(Query, q(Filters, Order, Offset, Limit)),
    (   Limit == 0
    ->  Es = []
    ;   select_episodes(Filters, Order, Offset, Limit, Es)
    ).

%!  episode_query(+Query, -Episode) is nondet.
%
%   Episode is one of episodes/2's, in order.

episode_query(Query, E) :-
    episodes(Query, Es),
    member(E, Es).

%!  episode_records(+Query, -Records) is det.
%
%   Records are the episode/2 records of episodes/2's episodes, in order.

episode_records(Query, Rs) :-
    episodes(Query, Es),
    maplist([E, R]>>once(episode(E, R)), Es, Rs).

% query_plan(+Query, -Plan): the filters checked and made ready (times to
% seconds, a type to the types below it, a place to its room, a sequence
% to its episodes) and the ordering options.
query_plan(Query, q(Filters, Order, Offset, Limit)) :-
    must_be(list, Query),
    maplist(check_option, Query),
    option(order(Order), Query, asc),
    option(offset(Offset), Query, 0),
    option(limit(Limit), Query, inf),
    include([X]>>( \+ ordering(X) ), Query, Fs0),
    maplist(filter_ready, Fs0, Filters).

ordering(order(_)).
ordering(limit(_)).
ordering(offset(_)).

check_option(X) :-
    (   var(X)
    ->  instantiation_error(X)
    ;   option_type(X, Check)
    ->  call(Check)
    ;   domain_error(episode_query, X)
    ).

option_type(type(T), must_be(atom, T)).
option_type(since(T), must_be(atom, T)).
option_type(until(T), must_be(atom, T)).
option_type(weekday(D), must_be(oneof([monday, tuesday, wednesday, thursday, friday,
                                         saturday, sunday]), D)).
option_type(part_of_day(P), must_be(oneof([morning, afternoon, evening, night]), P)).
option_type(where(P), must_be(ground, P)).
option_type(about(O), must_be(atom, O)).
option_type(critical(C), must_be(atom, C)).
option_type(kind(K), must_be(oneof([appears, resolves]), K)).
option_type(sequence(E), must_be(atom, E)).
option_type(order(O), must_be(oneof([asc, desc]), O)).
option_type(limit(N), must_be(nonneg, N)).
option_type(offset(N), must_be(nonneg, N)).

filter_ready(type(T), types(T, Ts)) :- !,
    types_below(T, Ts).
filter_ready(since(T), since(S)) :- !,
    query_time(T, S).
filter_ready(until(T), until(S)) :- !,
    query_time(T, S).
filter_ready(where(P0), where(P)) :- !,
    known_place(P0, P).
filter_ready(critical(C), critical(C, Cs)) :- !,
    findall(C1, world_critical_isa(C1, C), Cs0),
    sort(Cs0, Cs).
filter_ready(sequence(E), sequence(E, Es)) :- !,
    episode_sequence(E, Es).
filter_ready(F, F).

% A place of a query: a room of the map (memory_place/2), or, without a
% map, a region of the background or of an episode.
known_place(P0, P) :-
    memory_place(P0, P),
    (   ( topo_region(_, P) ; world_region(P) ; event_at(P, _) )
    ->  true
    ;   existence_error(place, P)
    ).

% the types at or below T: those whose generic frame is T's or below it
types_below(T, Ts) :-
    (   event_type(T, G, _)
    ->  findall(T1, ( event_type(T1, G1, _), frame_isa(G1, G) ), Ts0),
        sort(Ts0, Ts)
    ;   existence_error(event_type, T)
    ).

% A time of a query: ISO 8601 local time, or a date (its midnight).
query_time(T, S) :-
    (   time_stamp(T, S)
    ->  true
    ;   atom_length(T, 10), atom_concat(T, 'T00:00', T1), time_stamp(T1, S)
    ->  true
    ;   domain_error(iso_8601_time, T)
    ).

% select_episodes(+Filters, +Order, +Offset, +Limit, -Episodes)
select_episodes(Fs, Order, Offset, Limit, Es) :-
    (   memberchk(sequence(_, Cands), Fs)
    ->  include(passes(Fs), Cands, Passed),
        map_list_to_pairs(episode_key, Passed, Keyed0),
        sort(1, @<, Keyed0, Keyed1),
        (   Order == desc -> reverse(Keyed1, Keyed) ; Keyed = Keyed1 ),
        pairs_values(Keyed, All),
        window(All, Offset, Limit, Es)
    ;   day_range(Fs, First, Last)
    ->  (   Limit == inf -> Want = inf ; Want is Offset + Limit ),
        (   Order == asc
        ->  walk_days(First, Last, 1, Fs, Want, [], Found)
        ;   walk_days(Last, First, -1, Fs, Want, [], Found)
        ),
        window(Found, Offset, Limit, Es)
    ;   Es = []
    ).

% The episodes of one day that the most selective indexed filter finds.
day_candidates(Fs, Day, Es) :-
    (   memberchk(about(O), Fs)
    ->  findall(E, event_about_on(O, Day, E), Es)
    ;   memberchk(types(_, Ts), Fs)
    ->  findall(E, ( member(T, Ts), memory_typed_on(T, Day, E) ), Es)
    ;   memberchk(where(P), Fs)
    ->  findall(E, event_at_on(P, Day, E), Es0),
        sort(Es0, Es)
    ;   findall(E, event_on_day(Day, E), Es)
    ).

passes(Fs, E) :-
    memory_event(E, Secs, _, C, K),
    forall(member(F, Fs), filter_holds(F, E, Secs, C, K)).

filter_holds(types(_, Ts), E, _, _, _) :-
    episode_type(E, T), memberchk(T, Ts).
filter_holds(since(S), _, Secs, _, _) :-
    Secs >= S.
filter_holds(until(S), _, Secs, _, _) :-
    Secs < S.
filter_holds(weekday(D), _, Secs, _, _) :-
    event_when(Secs, D, _).
filter_holds(part_of_day(P), _, Secs, _, _) :-
    event_when(Secs, _, P).
filter_holds(where(P), E, _, _, _) :-
    event_at(P, E), !.
filter_holds(about(O), E, _, _, _) :-
    event_about(O, E), !.
filter_holds(critical(_, Cs), _, _, C, _) :-
    memberchk(C, Cs).
filter_holds(kind(K), _, _, _, K).
filter_holds(sequence(_, Es), E, _, _, _) :-
    memberchk(E, Es).

% An episode's place in time: its end time, then the order it was made in.
episode_key(E, k(Secs, N)) :-
    memory_event(E, Secs, _, _, _),
    event_number(E, N).

event_number(E, N) :-
    (   atom_concat(event_, A, E), atom_number(A, N0), integer(N0) -> N = N0 ; N = 0 ).

window(All, Offset, Limit, Es) :-
    (   Offset =:= 0 -> Rest = All
    ;   length(All, Len), Len =< Offset -> Rest = []
    ;   length(Skip, Offset), append(Skip, Rest, All)
    ),
    (   Limit == inf -> Es = Rest
    ;   length(Rest, Len2), Len2 =< Limit -> Es = Rest
    ;   length(Es, Limit), append(Es, _, Rest)
    ).

% The days to walk: the memory's, narrowed by since/until.
day_range(Fs, First, Last) :-
    event_days(F0, L0),
    (   memberchk(since(S), Fs) -> seconds_day(S, SD), F is max(F0, SD) ; F = F0 ),
    (   memberchk(until(U), Fs) -> seconds_day(U, UD), L is min(L0, UD) ; L = L0 ),
    F =< L,
    First = F, Last = L.

% walk_days(+Day, +End, +Step, +Filters, +Want, +Acc, -Found): the
% episodes of the days from Day to End that pass, in the walk's order,
% until Want are found.
walk_days(Day, End, Step, _Fs, Want, Acc, Found) :-
    (   ( Step > 0 -> Day > End ; Day < End )
    ;   Want \== inf, length(Acc, N), N >= Want
    ),
    !,
    reverse(Acc, Found0),
    (   Want == inf -> Found = Found0 ; take(Want, Found0, Found) ).
walk_days(Day, End, Step, Fs, Want, Acc0, Found) :-
    (   day_may_pass(Fs, Day)
    ->  day_candidates(Fs, Day, Es0),
        include(passes(Fs), Es0, Es1),
        map_list_to_pairs(episode_key, Es1, K0),
        sort(1, @<, K0, K1),
        pairs_values(K1, Es2),
        (   Step > 0 -> reverse(Es2, Rev) ; Rev = Es2 ),
        append(Rev, Acc0, Acc)        % Acc holds the found ones newest-in-walk first
    ;   Acc = Acc0
    ),
    Day1 is Day + Step,
    walk_days(Day1, End, Step, Fs, Want, Acc, Found).

% a day whose weekday the query rules out is not looked at
day_may_pass(Fs, Day) :-
    (   memberchk(weekday(D), Fs)
    ->  seconds_day(Secs, Day),
        event_when(Secs, D, _)
    ;   true
    ).

take(N, Xs, Ys) :-
    length(Xs, Len),
    (   Len =< N -> Ys = Xs ; length(Ys, N), append(Ys, _, Xs) ).

		 /*******************************
		 *          NAVIGATION          *
		 *******************************/

%!  episode_next(+Episode, -Next) is semidet.
%
%   Next is the episode right after Episode in time (end time, then the
%   order they were made in).  Fails for the last one.
%
%   @error existence_error(episode, Episode)

episode_next(E, Next) :-
    neighbour(E, 1, Next).

%!  episode_previous(+Episode, -Previous) is semidet.
%
%   Previous is the episode right before Episode in time.  Fails for the
%   first one.
%
%   @error existence_error(episode, Episode)

episode_previous(E, Prev) :-
    neighbour(E, -1, Prev).

neighbour(E, Step, X) :-
    must_be(atom, E),
    (   memory_event(E, Secs, _, _, _)
    ->  true
    ;   existence_error(episode, E)
    ),
    episode_key(E, K),
    event_days(First, Last),
    seconds_day(Secs, Day),
    (   Step > 0 -> End = Last ; End = First ),
    neighbour_from(Day, End, Step, K, X).

neighbour_from(Day, End, Step, K, X) :-
    ( Step > 0 -> Day =< End ; Day >= End ),
    findall(K1-E1, ( event_on_day(Day, E1), episode_key(E1, K1),
                     ( Step > 0 -> K1 @> K ; K1 @< K ) ), Ps),
    (   Ps \== []
    ->  sort(Ps, Sorted),
        (   Step > 0 -> Sorted = [_-X|_] ; last(Sorted, _-X) )
    ;   Day1 is Day + Step,
        neighbour_from(Day1, End, Step, K, X)
    ).

%!  episode_sequence(+Episode, -Episodes) is det.
%
%   Episodes are those of Episode's sequence, Episode among them, in time
%   order: the episodes linked to it through connected events
%   (event_link/3), in either direction, and those linked to them.
%
%   @error existence_error(episode, Episode)

episode_sequence(E, Es) :-
    must_be(atom, E),
    (   memory_event(E, _, _, _, _)
    ->  true
    ;   existence_error(episode, E)
    ),
    linked([E], [E], All),
    include([X]>>memory_event(X, _, _, _, _), All, Kept),
    map_list_to_pairs(episode_key, Kept, Ks0),
    keysort(Ks0, Ks),
    pairs_values(Ks, Es).

linked([], Seen, Seen).
linked([E|Queue], Seen0, Seen) :-
    findall(X, ( event_link(E, X, _) ; event_link(X, E, _) ), Xs0),
    sort(Xs0, Xs),
    ord_subtract(Xs, Seen0, New),
    ord_union(Seen0, New, Seen1),
    append(Queue, New, Queue1),
    linked(Queue1, Seen1, Seen).

		 /*******************************
		 *        RETRIEVAL BY CUE      *
		 *******************************/

%!  episodes_retrieve(+Cue, +Options, -Matches) is det.
%
%   Matches are the stored episodes most like Cue, best first, each
%   match(Episode, Score, Typed, Slots).  Cue is a list of what is known
%   of an event:
%
%     - effects(Literals): atoms observed to start holding (not(Atom) for
%       one that stopped);
%     - time(Time): when (ISO 8601); it stands for its date, weekday and
%       part of the day;
%     - weekday(D), part_of_day(P): when, as the time frames name it;
%     - where(Place): a room, or at(X, Y);
%     - about(O): an object or person involved.
%
%   Ranking: when the cue has effects, it is recalled as an event would
%   be (memory_recall/2 on a supposed event, event_suppose/2), and the
%   episodes of the types whose policy matches it come first (Typed is
%   the type, else `none`).  Within that, episodes are ranked by graded
%   leaf overlap (Score): an effect of the cue weighs by how rare it is
%   among the episodes' effects (1 + ln((N + 1) / (n + 1)) for n
%   episodes of the N the memory made, events_made/1), fully when it is
%   an effect of the episode, half when it is one of its intermediate
%   actions' or an effect of the same predicate on objects of the same
%   classes; a date weighs 2, and a weekday, a part of the day, a place
%   and an object 1 each.  Ties go to the most recent
%   episode (Soar's rule).  Slots explain the score item by item:
%   slot(Item, How, Weight), How one of `effect`, `intermediate`,
%   like(Literal), `same`, differs(Value) or `missing`.
%
%   Options: limit(N) (default 3), prohibit(Episodes) (never these),
%   before(T) and after(T) (ended before or after T, a time or an
%   episode), strategy(S) (`auto`, `bounds` or `walk`: how candidates are
%   visited, below; the matches are the same).
%
%   Candidates are the episodes that share an effect with the cue, else
%   an object of its effects.  Each gets a cheap upper bound of its score
%   and full scores are computed in the order of the bounds until no
%   later one can enter the best Limit; when more than 1000 share an
%   effect, the days are walked from the newest instead, until no older
%   episode can enter.  A cue whose effects and objects are in no episode
%   compares the episodes of its object, date or place, and a cue of a
%   weekday or part of the day only, every episode.
%
%   @error domain_error(cue, X) for an item that is none of the above

episodes_retrieve(Cue, Options, Matches) :-
    must_be(list, Cue),
    must_be(list, Options),
    maplist(check_cue, Cue),
    option(limit(Limit), Options, 3),
    must_be(nonneg, Limit),
    option(strategy(Strategy), Options, auto),
    must_be(oneof([auto, bounds, walk]), Strategy),
    option(prohibit(Prohibited0), Options, []),
    must_be(list(atom), Prohibited0),
    sort(Prohibited0, Prohibited),
    bound(before, Options, Before),
    bound(after, Options, After),
    cue_ready(Cue, Ready),
    cue_types(Ready, Typed),
    R = r(Ready, Typed, Prohibited, Before, After),
    (   walks(Strategy, Ready)
    ->  walk_retrieve(R, Limit, Ranked)
    ;   posting_candidates(Ready, Exact)
    ->  bounded(Exact, R, Bounded0),
        sort(1, @>=, Bounded0, Bounded),
        best_scored(Bounded, R, Limit, [], Ranked)
    ;   cue_candidates(Ready, Cands0),
        sort(Cands0, Cands),
        include(admitted(R), Cands, Allowed),
        maplist(scored(R), Allowed, Scored),
        sort(1, @>=, Scored, Ranked0),
        take(Limit, Ranked0, Ranked)
    ),
    pairs_values(Ranked, Matches).

% Whether to walk the days (walk_retrieve/3) rather than bound every
% candidate: asked to, or, by default, when more than 1000 episodes share
% an effect with the cue (fewer of them are looked at so).  Either gives
% the same matches.
walks(walk, c(Effs, _, _, _, _)) :-
    member(L-_, Effs), event_literal_count(L, N), N > 0, !.
walks(auto, c(Effs, _, _, _, _)) :-
    Effs \== [],
    aggregate_all(sum(N), ( member(L-_, Effs), event_literal_count(L, N) ), Total),
    Total > 1000.

% walk_retrieve(+R, +Limit, -Ranked): the episodes of the cue's own day
% first, then those of every other day from the newest back, each day's
% that share an effect with the cue scored into the best Limit so far,
% until the Limit-th best can no longer be beaten by one of the days
% left: it is typed if any type matched, and scores what an episode of
% those days could at most (every effect, weekday, part of the day, place
% and object of the cue), or as much and is later than they are (the
% cue's own day, walked first, may be older).
walk_retrieve(R, Limit, Ranked) :-
    R = r(c(Effs, _, When, Place, About), Typed, _, Before, After),
    (   Limit =:= 0
    ->  Ranked = []
    ;   event_days(First0, Last0)
    ->  ( Before == none -> Last = Last0 ; seconds_day(Before, BD), Last is min(Last0, BD) ),
        ( After == none -> First = First0 ; seconds_day(After, AD), First is max(First0, AD) ),
        effects_weight(Effs, EffMax),
        aggregate_all(sum(W), ( member(X, When), X \= day(_, _), when_weight(X, W) ), WhenMax),
        ( Place == none -> PlaceMax = 0 ; PlaceMax = 1 ),
        length(About, AboutMax),
        ( Typed == [] -> TypedMax = 0 ; TypedMax = 1 ),
        findall(D-W, ( member(weekday(D), When), when_weight(weekday(D), W) ), Weekdays),
        pairs_values(Weekdays, WeekdayWs),
        sum_list(WeekdayWs, WeekdayMax),
        Ceiling = ceiling(TypedMax, EffMax, Weekdays-WeekdayMax,
                          WhenMax - WeekdayMax + PlaceMax + AboutMax),
        (   memberchk(day(CueDay, _), When), between(First, Last, CueDay)
        ->  day_scored(Effs, CueDay, R, Limit, Ceiling, [], Top0)
        ;   CueDay = none, Top0 = []
        ),
        walk_back(Last, First, CueDay, Effs, R, Limit, Ceiling, Top0, Ranked)
    ;   Ranked = []
    ).

% the days left are Day and those before it: an episode of them scores at
% most every effect exactly and every weekday item of the cue
walk_back(Day, First, _, _, _, _, _, Top, Top) :-
    Day < First, !.
walk_back(Day, _, _, _, _, Limit, Ceiling, Top, Top) :-
    Ceiling = ceiling(_, EffMax, _-WeekdayMax, _),
    out_of_reach(Top, Limit, Ceiling, EffMax, WeekdayMax, Day),
    !.
walk_back(Day, First, CueDay, Effs, R, Limit, Ceiling, Top0, Top) :-
    (   Day == CueDay
    ->  Top1 = Top0
    ;   day_scored(Effs, Day, R, Limit, Ceiling, Top0, Top1)
    ),
    Day1 is Day - 1,
    walk_back(Day1, First, CueDay, Effs, R, Limit, Ceiling, Top1, Top).

% out_of_reach(+Top, +Limit, +Ceiling, +Exact, +Weekday, +Day): Top holds
% Limit matches and the last of them is at least what an episode that
% ended by the end of Day can score with exact effects that weigh Exact
% and weekday items that weigh Weekday (half of the other effects, and
% all of Ceiling's other items), typed if any type matched, or as much
% and later.
out_of_reach(Top, Limit, ceiling(TypedMax, EffMax, _, Rest), Exact, Weekday, Day) :-
    length(Top, Limit),
    last(Top, Kth-_),
    Up is round((Exact + (EffMax - Exact) / 2 + Weekday + Rest) * 1000) / 1000.0,
    seconds_day(DayStart, Day),
    After is DayStart + 86400,
    Kth @>= k(TypedMax, Up, After-0-[]).

% day_scored(+Effs, +Day, +R, +Limit, +Ceiling, +Top0, -Top): the
% episodes of Day that share an effect with the cue, scored into Top in
% the order of their bounds, as far as one can enter it (bounded/3,
% best_scored/5).  None is bounded when the day's ceiling cannot enter:
% its most exact effects' weight with half of the others', the cue's
% weekday if it is the day's, all of Ceiling's other items (Rest), typed
% if any type matched, and later than the day's last second.
day_scored(Effs, Day, R, Limit, Ceiling, Top0, Top) :-
    findall(E-W, ( member(L-W, Effs), event_literal_on(L, Day, E) ), Pairs),
    (   Pairs == []
    ->  Top = Top0
    ;   exact_weights(Pairs, Exact),
        (   Ceiling = ceiling(_, _, Weekdays-_, _),
            aggregate_all(max(X), member(_-X, Exact), XMax),
            seconds_day(DayStart, Day),
            event_when(DayStart, D, _),
            aggregate_all(sum(W), member(D-W, Weekdays), WD),
            out_of_reach(Top0, Limit, Ceiling, XMax, WD, Day)
        ->  Top = Top0
        ;   bounded(Exact, R, Bounded0),
            sort(1, @>=, Bounded0, Bounded),
            best_scored(Bounded, R, Limit, Top0, Top)
        )
    ).

% An episode the retrieval may return, and its end time: not prohibited,
% within the bounds.
admitted(R, E) :-
    admitted(R, E, _).

admitted(r(_, _, Prohibited, Before, After), E, Secs) :-
    \+ memberchk(E, Prohibited),
    memory_event(E, Secs, _, _, _),
    ( Before == none -> true ; Secs < Before ),
    ( After == none -> true ; Secs > After ).

% Key-Match of an episode: ranked by typed first, then score, then recency
% (recency/3).
scored(r(Ready, Typed, _, _, _), E, k(T1, S, Recency)-match(E, S, T, Slots)) :-
    memory_event(E, Secs, _, _, _),
    recency(Secs, E, Recency),
    cue_score(Ready, E, Secs, S, Slots),
    typed(Typed, E, T, T1).

typed(Typed, E, T, T1) :-
    (   episode_type(E, T0), memberchk(T0, Typed) -> T = T0, T1 = 1 ; T = none, T1 = 0 ).

% recency(+Seconds, +Episode, -Recency): an episode's place in time, its
% end time, then the order it was made in, as episode_key/2 orders them
% (event_N: a longer name is a later one, and at one length the names
% sort as the numbers do; cheaper than reading the number)
recency(Secs, E, Secs-L-E) :-
    atom_length(E, L).

% posting_candidates(+Ready, -Exact): E-Weight pairs, the candidates the
% postings of the cue's effects give (with the weight of the effects they
% have exactly), else those of their objects (weight 0).
posting_candidates(c(Effs, _, _, _, _), Exact) :-
    findall(E-W, ( member(L-W, Effs), event_literal(L, E) ), Pairs),
    Pairs \== [], !,
    exact_weights(Pairs, Exact).
posting_candidates(c(Effs, _, _, _, _), Exact) :-
    findall(O, ( member(L-_, Effs), literal_object(L, O) ), Os0),
    sort(Os0, Os),
    findall(E-0, ( member(O, Os), event_about(O, E) ), Exact0),
    Exact0 \== [],
    sort(Exact0, Exact).

% exact_weights(+Pairs, -Exact): E-Weight pairs of the effects the
% episodes have, summed by episode
exact_weights(Pairs, Exact) :-
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    findall(E-W, ( member(E-Ws, Groups), sum_list(Ws, W) ), Exact).

% Bounded are Upper-E for the admitted candidates, Upper a key no greater
% than any its full score can make: typed, the exact effects' weight plus
% half of every other effect's (the most an intermediate or like match
% adds), the when, place and object items it matches, and recency.
bounded(Exact, R, Bounded) :-
    R = r(c(Effs, _, When, Place, About), Typed, _, _, _),
    effects_weight(Effs, EffTotal),
    findall(k(T1, Up, Recency)-E,
            ( member(E-X, Exact),
              admitted(R, E, Secs),
              recency(Secs, E, Recency),
              seconds_day(Secs, Day),
              event_when(Secs, D, P),
              aggregate_all(sum(W), ( member(Y, When), when_matches(Y, Day, D, P),
                                      when_weight(Y, W) ), WW),
              ( place_matches(Place, E) -> PW = 1 ; PW = 0 ),
              aggregate_all(count, ( member(O, About), event_about(O, E) ), AW),
              Up0 is X + (EffTotal - X) / 2 + WW + PW + AW,
              Up is round(Up0 * 1000) / 1000.0,     % rounded as scores are
              typed(Typed, E, _, T1) ),
            Bounded).

% best_scored(+Bounded, +R, +Limit, +Top0, -Top): score the candidates in
% the order of their bounds, keeping the best Limit, until the Limit-th
% best is at least the next candidate's bound: no later one can enter.
best_scored([], _, _, Top, Top) :- !.
best_scored(_, _, Limit, Top, Top) :-
    Limit =:= 0, !.
best_scored([Up-E|Rest], R, Limit, Top0, Top) :-
    (   length(Top0, Limit),
        last(Top0, Kth-_),
        Kth @>= Up
    ->  Top = Top0
    ;   scored(R, E, Scored),
        sort(1, @>=, [Scored|Top0], Sorted),
        take(Limit, Sorted, Top1),
        best_scored(Rest, R, Limit, Top1, Top)
    ).

check_cue(X) :-
    (   var(X)
    ->  instantiation_error(X)
    ;   cue_item(X)
    ->  true
    ;   domain_error(cue, X)
    ).

cue_item(effects(Ls)) :- must_be(list, Ls).
cue_item(time(T)) :- must_be(atom, T).
cue_item(weekday(D)) :- option_type(weekday(D), G), call(G).
cue_item(part_of_day(P)) :- option_type(part_of_day(P), G), call(G).
cue_item(where(P)) :- must_be(ground, P).
cue_item(about(O)) :- must_be(atom, O).

% a bound of the retrieval: a time or an episode's, or none
bound(Name, Options, S) :-
    Opt =.. [Name, X],
    (   option(Opt, Options)
    ->  must_be(atom, X),
        (   memory_event(X, S0, _, _, _)
        ->  S = S0
        ;   query_time(X, S)
        )
    ;   S = none
    ).

% The cue with its time as a date, a weekday and a part of the day, its
% place as a room.
cue_ready(Cue, c(Effs, Secs, When, Place, About)) :-
    findall(L, ( member(effects(Ls), Cue), member(L, Ls) ), Ls0),
    sort(Ls0, Ls1),
    events_made(N),
    maplist(effect_weight(N), Ls1, Effs),
    (   memberchk(time(T), Cue)
    ->  query_time(T, Secs),
        event_when(Secs, D, P),
        seconds_day(Secs, Day),
        day_date(Day, Date),
        When0 = [day(Day, Date), weekday(D), part_of_day(P)]
    ;   Secs = none, When0 = []
    ),
    findall(weekday(D), member(weekday(D), Cue), Ds),
    findall(part_of_day(P), member(part_of_day(P), Cue), Ps),
    append([When0, Ds, Ps], When1),
    sort(When1, When),
    (   memberchk(where(P0), Cue) -> known_place(P0, Place) ; Place = none ),
    findall(O, member(about(O), Cue), About0),
    sort(About0, About).

% an effect of a cue weighs by how rare it is among the episodes' effects
effect_weight(N, L, L-W) :-
    event_literal_count(L, Df),
    W is 1 + log((N + 1) / (Df + 1)).

% The types whose policy matches the cue recalled as an event.
cue_types(c([], _, _, _, _), []) :- !.
cue_types(c(Effs, Secs, _, Place, _), Types) :-
    Effs = [_-_|_],
    pairs_keys(Effs, Literals),
    policies_compile_all,           % not inside the supposition, to be kept
    event_suppose(supposed(Secs, Place, Literals), recall_matches(Ms)),
    findall(T, member(T-_, Ms), Types0),
    sort(Types0, Types).

recall_matches(Ms, E) :-
    memory_recall(E, R),
    recall_parts(R, _, _, _, Ms, _).

% The candidates of a cue whose effects and their objects are in no
% episode: those of its objects, date or place, else (a cue of a weekday
% or part of the day only) every episode.
cue_candidates(c(_, _, When, Place, About), Es) :-
    (   About \== []
    ->  findall(E, ( member(O, About), event_about(O, E) ), Es)
    ;   memberchk(day(Day, _), When)
    ->  findall(E, event_on_day(Day, E), Es)
    ;   Place \== none
    ->  findall(E, event_at(Place, E), Es)
    ;   When \== []
    ->  findall(E, memory_event(E, _, _, _, _), Es)
    ;   Es = []
    ).

cue_score(c(Effs, _, When, Place, About), E, Secs, Score, Slots) :-
    findall(X, event_literal(X, E), EpEffs),
    (   event_intermediate(E, As)
    ->  findall(X, ( member(action(_, _, Eff), As), member(X, Eff) ), Inter)
    ;   Inter = []
    ),
    maplist(effect_slot(EpEffs, Inter), Effs, ESlots),
    event_when(Secs, D, P),
    seconds_day(Secs, Day),
    maplist(when_slot(Day, D, P), When, WSlots),
    (   Place == none -> PSlots = []
    ;   place_matches(Place, E) -> PSlots = [slot(where(Place), same, 1)]
    ;   places(E, _, End), PSlots = [slot(where(Place), differs(End), 0)]
    ),
    findall(slot(about(O), How, W),
            ( member(O, About),
              ( event_about(O, E) -> How = same, W = 1 ; How = missing, W = 0 ) ),
            OSlots),
    append([ESlots, WSlots, PSlots, OSlots], Slots),
    foldl([slot(_, _, W), S0, S1]>>(S1 is S0 + W), Slots, 0, Score0),
    Score is round(Score0 * 1000) / 1000.0.

effect_slot(EpEffs, Inter, L-Full, slot(effect(L), How, W)) :-
    (   memberchk(L, EpEffs)
    ->  How = effect, W = Full
    ;   memberchk(L, Inter)
    ->  How = intermediate, W is Full / 2
    ;   member(L2, EpEffs), literal_like(L, L2)
    ->  How = like(L2), W is Full / 2
    ;   How = missing, W = 0
    ).

% the same predicate, sign and arity, on objects of the same classes
literal_like(L1, L2) :-
    signed_atom(L1, S, A1), signed_atom(L2, S, A2),
    A1 =.. [Name|Args1], A2 =.. [Name|Args2],
    same_length(Args1, Args2),
    maplist(same_class, Args1, Args2).

signed_atom(not(A), negative, A) :- !.
signed_atom(A, positive, A).

same_class(X, Y) :-
    (   X == Y -> true
    ;   atom(X), atom(Y), world_class(X, C), world_class(Y, C)
    ).

% when_slot(+Day, +Weekday, +PartOfDay, +Item, -Slot): how an episode of
% that day, weekday and part of the day matches a when item of a cue
when_slot(Day, D, P, X, slot(Item, How, W)) :-
    when_item(X, Item),
    (   when_matches(X, Day, D, P)
    ->  How = same, when_weight(X, W)
    ;   when_value(X, Day, D, P, V), How = differs(V), W = 0
    ).

when_item(day(_, Date), date(Date)).
when_item(weekday(D), weekday(D)).
when_item(part_of_day(P), part_of_day(P)).

when_matches(day(D0, _), Day, _, _) :- D0 =:= Day.
when_matches(weekday(D0), _, D, _) :- D0 == D.
when_matches(part_of_day(P0), _, _, P) :- P0 == P.

when_weight(day(_, _), 2).
when_weight(weekday(_), 1).
when_weight(part_of_day(_), 1).

when_value(day(_, _), Day, _, _, Date) :- day_date(Day, Date).
when_value(weekday(_), _, D, _, D).
when_value(part_of_day(_), _, _, P, P).

% an episode started or ended in the cue's place
place_matches(Place, E) :-
    Place \== none,
    event_at(Place, E), !.

% the sum of the cue's effects' weights
effects_weight(Effs, W) :-
    pairs_values(Effs, Ws),
    sum_list(Ws, W).

% the date YYYY-MM-DD of a day number (event_on_day/2)
day_date(Day, Date) :-
    seconds_day(Secs, Day),
    stamp_date_time(Secs, DT, 'UTC'),
    format_time(atom(Date), '%F', DT).

		 /*******************************
		 *          EXPECTATIONS        *
		 *******************************/

%!  episode_expect(+Episode, -Expectation) is det.
%!  episode_expect(+Episode, +Options, -Expectation) is det.
%
%   What usually follows an episode of Episode's type, from the latest
%   past episodes of that type (those that ended before it; at most
%   window(N) of them, option, default 100: a robot's habits drift, and
%   the answer stays as fast in a long life):
%   Expectation is the dict `expect{type, occurrences, follows,
%   resolved_by}`, where `occurrences` counts those past episodes,
%   `follows` lists the types of the later episodes of their sequences
%   (episode_sequence/2) and `resolved_by` the types of the episodes that
%   resolved their critical state (their direct links, event_link/3):
%   each `follow{type, count, share, delay}`, `count` the past episodes
%   it followed (once each), `share` count / occurrences and `delay` the
%   median seconds from the past episode to it; most frequent first.  An
%   episode without a type expects nothing (occurrences 0).
%
%   @error existence_error(episode, Episode)

episode_expect(E, Expect) :-
    episode_expect(E, [], Expect).

episode_expect(E, Options, Expect) :-
    must_be(atom, E),
    must_be(list, Options),
    option(window(Window), Options, 100),
    must_be(positive_integer, Window),
    (   memory_event(E, Secs, _, _, _)
    ->  true
    ;   existence_error(episode, E)
    ),
    (   episode_type(E, T)
    ->  select_episodes([types(T, [T]), until(Secs)], desc, 0, Window, Ps),
        findall(P-PS, ( member(P, Ps), memory_event(P, PS, _, _, _) ), Past),
        length(Past, N),
        findall(t(FT, P, D), ( member(P-PS, Past), later_in_sequence(P, PS, F, FS),
                               episode_type_or_none(F, FT), D is FS - PS ), Fs),
        findall(t(FT, P, D), ( member(P-PS, Past), event_link(P, F, _),
                               memory_event(F, FS, _, _, _),
                               episode_type_or_none(F, FT), D is FS - PS ), Rs),
        followers(Fs, N, Follows),
        followers(Rs, N, Resolved)
    ;   T = none, N = 0, Follows = [], Resolved = []
    ),
    Expect = expect{type:T, occurrences:N, follows:Follows, resolved_by:Resolved}.

later_in_sequence(P, PS, F, FS) :-
    episode_sequence(P, Seq),
    member(F, Seq),
    F \== P,
    memory_event(F, FS, _, _, _),
    FS >= PS.

episode_type_or_none(E, T) :-
    ( episode_type(E, T0) -> T = T0 ; T = none ).

% Group t(Type, Past, Delay) by type: a past episode that a type followed
% several times counts once, with its shortest delay.
followers(Triples, N, Follows) :-
    msort(Triples, Sorted),
    first_of_each(Sorted, Firsts),
    findall(T-D, member(t(T, _, D), Firsts), Pairs),
    group_pairs_by_key(Pairs, Groups),
    findall(C-follow{type:T, count:C, share:Share, delay:Median},
            ( member(T-Ds, Groups),
              length(Ds, C),
              Share is round(C / max(N, 1) * 1000) / 1000.0,
              median(Ds, Median) ),
            Keyed),
    sort(1, @>=, Keyed, Ranked),
    pairs_values(Ranked, Follows).

first_of_each([], []).
first_of_each([t(T, P, D)|Ts], [t(T, P, D)|Fs]) :-
    skip_same(T, P, Ts, Rest),
    first_of_each(Rest, Fs).

skip_same(T, P, [t(T1, P1, _)|Ts], Rest) :-
    T1 == T, P1 == P, !,
    skip_same(T, P, Ts, Rest).
skip_same(_, _, Ts, Ts).

median(Xs, M) :-
    msort(Xs, S),
    length(S, L),
    (   L =:= 0 -> M = 0
    ;   I is L // 2,
        (   L mod 2 =:= 1
        ->  nth0(I, S, M)
        ;   I0 is I - 1, nth0(I0, S, A), nth0(I, S, B), M is (A + B) / 2
        )
    ).
