% Unit tests of events.pl: from observations to events (algorithms 15 to 20).
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(events).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(frames).
:- use_module(scenario).
:- use_module(events).
:- use_module(matching, [path_values/3]).

% The background, written to a temporary scenario file and read back as
% scenario_read/2 reads any scenario; the file is gone before a test runs.
background_clauses([
    scenario(events_units, "background of the events unit tests"),
    region(kitchen), region(hallway),
    object(glass_1, glass), object(glass_2, glass), object(remote_1, remote),
    object(shelf, shelf), object(table, table), object(floor, floor),
    object(jack, friend), object(door_1, door), object(owner, person),
    subclass(friend, person),
    critical_class(hazard, 1, none),
    critical_class(hospitality, 2, none),
    critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]),
    critical_state(hospitality, at_house(P), [isa(P, friend), \+ holding(P, _)]),
    critical_class(security, 3, none),
    critical_state(security, open(D), [isa(D, door), \+ home(owner)])
]).

background :-
    kb_open_memory([]),
    read_background(S),
    memory_background(S).

read_background(S) :-
    tmp_file_stream(text, File, Out),
    call_cleanup(( call_cleanup(write_background(Out), close(Out)),
                   scenario_read(File, S) ),
                 delete_file(File)).

write_background(Out) :-
    background_clauses(Cs),
    forall(member(C, Cs), portray_clause(Out, C)).

fresh :-
    background.

obs(Iso, Region, Atoms, Result) :-
    time_stamp(Iso, Secs),
    memory_observe(Iso, Secs, Region, Atoms, Result).

% an observation that must make an event
ev(Iso, Region, Atoms, E) :-
    obs(Iso, Region, Atoms, R),
    (   R = event(E, _, _)
    ->  true
    ;   throw(error(no_event(Iso, Atoms, R), _))
    ).

% A glass is put on the table, then the remote; then the glass falls and
% breaks while the remote is put on the shelf.
glass_breaks_with_clutter(E) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    obs('2026-03-02T08:05:00', kitchen, [on(remote_1, table)], none),
    ev('2026-03-02T08:10:00', kitchen,
       [on(glass_1, floor), broken(glass_1), on(remote_1, shelf)], E).

% the objects named by the arguments of an action's literals
action_objects(E, Os) :-
    findall(O, ( frame_get(E, action, A),
                 ( frame_get(A, effects, P) ; frame_get(A, preconditions, P) ),
                 frame_get(P, arguments, Args), member(OF, Args),
                 frame_get(OF, name, O) ), Os0),
    sort(Os0, Os).

relation_of(CE, Rel) :-
    frame_get(CE, temporal_relation, R),
    frame_get(R, relation, Rel).

		 /*******************************
		 *     THE CRITICAL PART        *
		 *******************************/

test(event_action_is_only_the_critical_part, [setup(fresh), cleanup(kb_close), Os == [floor, glass_1, table]]) :-
    glass_breaks_with_clutter(E),
    action_objects(E, Os).

test(event_effects_are_the_critical_literals, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    path_values(E, action/effects/on(1)/name, [glass_1]),
    path_values(E, action/effects/on(2)/name, [floor]),
    path_values(E, action/effects/broken(1)/name, [glass_1]),
    path_values(E, action/effects/not(on(2))/name, [table]),
    frame_values(E, action, [A]),
    frame_values(A, effects, Effects),
    length(Effects, 3).

test(clutter_is_an_intermediate_action_of_the_event, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    time_stamp('2026-03-02T08:10:00', S),
    event_intermediate(E, As),
    last(As, action(S1, Pre, Eff)),
    S1 =:= S,
    Pre == [not(on(remote_1, shelf)), on(remote_1, table)],
    Eff == [not(on(remote_1, table)), on(remote_1, shelf)].

test(event_result_names_the_critical_class_and_kind,
     [setup(fresh), cleanup(kb_close), R-K == hazard-appears]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    obs('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], event(E, R, K)),
    memory_event(E, _, '2026-03-02T08:10:00', R, K).

		 /*******************************
		 *     NON-CRITICAL ACTIONS     *
		 *******************************/

test(non_critical_snapshot_makes_no_event, [setup(fresh), cleanup(kb_close), R == none]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], R),
    \+ memory_event(_, _, _, _, _).

test(unchanged_snapshot_makes_no_event, [setup(fresh), cleanup(kb_close), R == none]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, floor), broken(glass_1)], event(_, _, _)),
    obs('2026-03-02T08:05:00', kitchen, [on(glass_1, floor)], R),
    aggregate_all(count, memory_event(_, _, _, _, _), 1).

test(non_critical_snapshots_are_intermediate_actions_of_the_next_event, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    time_stamp('2026-03-02T08:00:00', S1),
    time_stamp('2026-03-02T08:05:00', S2),
    event_intermediate(E, [ action(T1, [not(on(glass_1, table))], [on(glass_1, table)]),
                            action(T2, [not(on(remote_1, table))], [on(remote_1, table)]),
                            _ ]),
    T1 =:= S1, T2 =:= S2.

test(intermediate_actions_belong_to_one_event, [setup(fresh), cleanup(kb_close), As == []]) :-
    glass_breaks_with_clutter(_),
    ev('2026-03-02T08:30:00', kitchen, [not(on(glass_1, floor))], E2),
    event_intermediate(E2, As).

test(event_starts_at_its_first_intermediate_action,
     [setup(fresh), cleanup(kb_close), T0-T1 == time_2026_3_2_8_0-time_2026_3_2_8_10]) :-
    glass_breaks_with_clutter(E),
    frame_get(E, start_time, T0),
    frame_get(E, end_time, T1).

		 /*******************************
		 *        COMPUTED FRAMES       *
		 *******************************/

test(event_frame_is_computed_from_the_event, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    frame_exists(E),
    frame_kind(E, instance),
    frame_parents(E, [event]),
    frame_get(E, end_location, location_kitchen),
    frame_get(E, start_location, location_kitchen),
    frame_get(E, action, A),
    frame_exists(A).

test(event_frame_cannot_be_changed,
     [setup(fresh), cleanup(kb_close), throws(error(permission_error(modify, computed_frame, _), _))]) :-
    glass_breaks_with_clutter(E),
    frame_put(E, end_location, location_hallway).

test(time_frame_is_computed_from_its_name, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    frame_get(E, end_time, T),
    T == time_2026_3_2_8_10,
    frame_exists(T),
    frame_parents(T, [time]),
    frame_get(T, year, 2026), frame_get(T, month, 3), frame_get(T, day, 2),
    frame_get(T, weekday, monday),
    frame_get(T, hour, 8), frame_get(T, minute, 10),
    frame_get(T, part_of_day, morning).

test(any_valid_time_name_is_a_time_frame, [setup(fresh), cleanup(kb_close)]) :-
    frame_exists(time_2030_12_25_22_59),
    frame_get(time_2030_12_25_22_59, weekday, wednesday),
    frame_get(time_2030_12_25_22_59, part_of_day, night),
    \+ frame_exists(time_2026_13_1_0_0),
    \+ frame_exists(time_2026_3_2_8),
    \+ frame_exists(time_2026_3_2_24_0).

test(time_frame_cannot_be_changed,
     [setup(fresh), cleanup(kb_close), throws(error(permission_error(modify, computed_frame, time_2026_3_2_8_10), _))]) :-
    frame_put(time_2026_3_2_8_10, hour, 9).

test(location_frame_is_computed_from_its_name, [setup(fresh), cleanup(kb_close)]) :-
    frame_exists(location_kitchen),
    frame_parents(location_kitchen, [location]),
    frame_get(location_kitchen, room_name, kitchen),
    frame_get(location_pantry, room_name, pantry).

test(location_frame_cannot_be_changed,
     [setup(fresh), cleanup(kb_close), throws(error(permission_error(modify, computed_frame, location_kitchen), _))]) :-
    frame_put(location_kitchen, room_name, hallway).

		 /*******************************
		 *        SHARED FRAMES         *
		 *******************************/

% The glass breaks, is swept up, and falls again: the two actions differ
% (the first also breaks it and takes it off the table), and share the
% frame of on(glass_1, floor).
test(same_critical_literal_shares_one_predicate_frame, [setup(fresh), cleanup(kb_close)]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    ev('2026-03-02T08:20:00', kitchen, [not(on(glass_1, floor))], _),
    ev('2026-03-02T08:30:00', kitchen, [on(glass_1, floor)], E3),
    frame_get(E1, action, A1), frame_get(E3, action, A3),
    A1 \== A3,
    findall(P, ( frame_get(A1, effects, P), frame_get(P, name, on),
                 frame_get(P, negated, false) ), [P1]),
    findall(P, ( frame_get(A3, effects, P), frame_get(P, name, on),
                 frame_get(P, negated, false) ), [P3]),
    P1 == P3.

test(same_critical_action_shares_one_action_frame, [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:40:00', hallway, [at_house(jack)], E1),
    ev('2026-03-02T09:40:00', hallway, [not(at_house(jack))], _),
    ev('2026-03-09T08:40:00', hallway, [at_house(jack)], E3),
    frame_get(E1, action, A1), frame_get(E3, action, A3),
    A1 == A3.

		 /*******************************
		 *       CONNECTED EVENTS       *
		 *******************************/

test(resolving_event_is_connected_to_the_event_that_made_the_state_appear,
     [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    obs('2026-03-02T08:20:00', kitchen, [on(remote_1, shelf)], none),
    obs('2026-03-02T08:30:00', kitchen, [not(on(glass_1, floor))], event(E2, hazard, resolves)),
    frame_values(E2, connected_events, [CE]),
    frame_get(CE, event, E1),
    relation_of(CE, precedes).

test(appearing_event_has_no_connected_event, [setup(fresh), cleanup(kb_close), CEs == []]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    frame_values(E1, connected_events, CEs).

% The appearing event lasts from 08:00 to 08:10, and the resolution
% starts with an intermediate action at 08:10: their intervals meet.
test(connected_event_relation_follows_the_intervals, [setup(fresh), cleanup(kb_close), Rel == meets]) :-
    obs('2026-03-02T08:00:00', kitchen, [on(glass_1, table)], none),
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    obs('2026-03-02T08:10:00', kitchen, [on(remote_1, shelf)], none),
    ev('2026-03-02T08:30:00', kitchen, [not(on(glass_1, floor))], E2),
    frame_values(E2, connected_events, [CE]),
    frame_get(CE, event, E1),
    relation_of(CE, Rel).

test(resolved_state_is_connected_to_its_latest_appearance, [setup(fresh), cleanup(kb_close), Es == [E3]]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], _E1),
    ev('2026-03-02T08:20:00', kitchen, [not(on(glass_1, floor))], _E2),
    ev('2026-03-02T08:30:00', kitchen, [on(glass_1, floor)], E3),
    ev('2026-03-02T08:40:00', kitchen, [not(on(glass_1, floor))], E4),
    findall(E, ( frame_get(E4, connected_events, CE), frame_get(CE, event, E) ), Es).

		 /*******************************
		 *          FORGETTING          *
		 *******************************/

test(forget_purge_removes_the_episode, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    events_forget(E, purge),
    \+ memory_event(E, _, _, _, _),
    \+ event_intermediate(E, _),
    \+ frame_exists(E).

test(forget_leaves_the_other_episodes, [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    ev('2026-03-02T08:40:00', hallway, [at_house(jack)], E2),
    events_forget(E1, purge),
    findall(E, memory_event(E, _, _, _, _), [E2]),
    frame_get(E2, end_location, location_hallway).

test(forget_keep_case_keeps_the_frame_as_a_case, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    frame_get(E, action, A),
    events_forget(E, keep_case),
    \+ memory_event(E, _, _, _, _),
    frame_exists(E),
    frame_get(E, action, A),
    frame_get(E, end_time, time_2026_3_2_8_10).

test(forget_purge_removes_a_kept_case, [setup(fresh), cleanup(kb_close)]) :-
    glass_breaks_with_clutter(E),
    events_forget(E, keep_case),
    frame_exists(E),
    events_forget(E, purge),
    \+ frame_exists(E).

test(a_forgotten_episode_is_no_connected_event, [setup(fresh), cleanup(kb_close), CEs == []]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    events_forget(E1, purge),
    ev('2026-03-02T08:30:00', kitchen, [not(on(glass_1, floor))], E2),
    frame_values(E2, connected_events, CEs).

% White box: "any open critical state it made" is removed, which no API
% shows (a connected event is only found for an event still kept).
test(forget_removes_the_open_state_of_the_episode, [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E1),
    events:open_state_(_, E1),
    events_forget(E1, keep_case),
    \+ events:open_state_(_, E1).

test(forget_refuses_an_unknown_way_and_keeps_the_episode, [setup(fresh), cleanup(kb_close)]) :-
    ev('2026-03-02T08:10:00', kitchen, [on(glass_1, floor), broken(glass_1)], E),
    catch(events_forget(E, all), error(_, _), Refused = true),
    Refused == true,
    memory_event(E, _, _, _, _).

		 /*******************************
		 *           OBJECTS            *
		 *******************************/

test(event_objects_of_the_action, [setup(fresh), cleanup(kb_close), Os == [jack]]) :-
    ev('2026-03-02T08:40:00', hallway, [at_house(jack)], E),
    event_objects(E, Os).

test(event_objects_include_the_intermediate_actions,
     [setup(fresh), cleanup(kb_close), Os == [floor, glass_1, remote_1, shelf, table]]) :-
    glass_breaks_with_clutter(E),
    event_objects(E, Os).

test(object_frames_are_made_for_the_background_objects, [setup(fresh), cleanup(kb_close)]) :-
    frame_get(o_remote_1, name, remote_1),
    frame_get(o_remote_1, class, remote),
    frame_get(o_jack, class, friend).

% A state resolved only by a literal about another object (the door stays
% open, its owner comes home) keeps the whole change as its action.
test(state_changed_about_another_object_keeps_the_whole_change,
     [setup(fresh), cleanup(kb_close), Os == [owner]]) :-
    ev('2026-03-02T08:00:00', hallway, [open(door_1)], _),
    ev('2026-03-02T09:00:00', hallway, [home(owner)], E),
    action_objects(E, Os).

:- end_tests(events).
