% Unit tests of episodes.pl: queries, navigation, retrieval by cue,
% expectations.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(episodes).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(kb).
:- use_module(scenario).
:- use_module(events).
:- use_module(episodic).
:- use_module(episodes).
:- use_module(frames, [frame_define/3]).
:- use_module(recall, [event_type/3, event_type_add/2]).

background_clauses([
    scenario(episodes_units, "background of the episodes unit tests"),
    region(kitchen), region(hallway), region(living_room),
    object(glass_1, glass), object(glass_2, glass), object(floor, floor),
    object(jack, friend), object(mia, friend), object(cup_1, cup), object(cup_2, cup),
    object(brush, brush),
    subclass(friend, person),
    critical_class(hazard, 1, none),
    critical_class(hospitality, 2, none),
    critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]),
    critical_state(hospitality, at_house(P), [isa(P, friend), \+ holding(P, _)])
]).

read_background(S) :-
    tmp_file_stream(text, File, Out),
    call_cleanup(( call_cleanup(forall(( background_clauses(Cs), member(C, Cs) ),
                                       portray_clause(Out, C)),
                                close(Out)),
                   scenario_read(File, S) ),
                 delete_file(File)).

% Two visits of Jack, each served, one of Mia, and a glass that breaks and
% is swept: the events in order E1 ... E7 (Jack leaving makes none).
memory(Es) :-
    kb_open_memory([]),
    read_background(S),
    memory_background(S),
    foldl(step, [ s('2026-03-02T09:00', hallway, [at_house(jack)], jack_visits),
                  s('2026-03-02T09:10', living_room, [holding(jack, cup_1)], serve_tea),
                  s('2026-03-03T18:00', kitchen, [on(glass_1, floor), broken(glass_1)], glass_breaks),
                  s('2026-03-03T18:05', kitchen, [not(on(glass_1, floor))], sweep),
                  s('2026-03-09T09:00', hallway, [not(holding(jack, cup_1)), not(at_house(jack))], none),
                  s('2026-03-09T09:30', hallway, [at_house(jack)], jack_visits),
                  s('2026-03-09T09:45', living_room, [holding(jack, cup_2)], serve_tea),
                  s('2026-03-10T20:00', hallway, [at_house(mia)], mia_visits)
                ], [], Es0),
    reverse(Es0, Es).

step(s(T, R, Atoms, Label), Es0, Es) :-
    memory_observe_recall(T, R, Atoms, Result),
    (   Result = ev(E, _, _, Recall, _)
    ->  ( Label == none -> true ; memory_train(E, Label, Recall) ),
        Es = [E|Es0]
    ;   Es = Es0
    ).

test(by_type, [true(Ts == [['2026-03-02T09:00', '2026-03-09T09:30']])]) :-
    memory(_),
    findall(Is, ( episodes([type(jack_visits)], Es),
                  maplist([E, I]>>memory_event(E, _, I, _, _), Es, Is) ), Ts).

% a type whose generic frame is below jack_visits's: its episodes are
% jack_visits's too, not the other way round
test(by_type_and_the_types_below_it, [true(X == [E1, E5, E9]-[E9])]) :-
    memory([E1, _, _, _, E5|_]),
    event_type(jack_visits, G, _),
    frame_define(jack_later_visit_g, [G], []),
    event_type_add(jack_later_visit, jack_later_visit_g),
    foldl(step, [ s('2026-03-16T09:00', hallway, [not(holding(jack, cup_2)), not(at_house(jack))], none),
                  s('2026-03-16T09:30', hallway, [at_house(jack)], jack_later_visit) ],
          [], [E9|_]),
    episodes([type(jack_visits)], Es),
    episodes([type(jack_later_visit)], Fs),
    X = Es-Fs.

test(about_and_place, [true(Es == [E5, E1])]) :-
    memory([E1, _, _, _, E5|_]),
    episodes([about(jack), where(hallway), order(desc)], Es).

test(time_range_limit_offset, [true(Es == [E3, E4])]) :-
    memory([_, _, E3, E4|_]),
    episodes([since('2026-03-02T09:05'), until('2026-03-09'), offset(1)], Es0),
    Es0 = [_|_],
    episodes([since('2026-03-03'), limit(2)], Es).

test(weekday_and_part_of_day, [true(Es == [E1, E5])]) :-
    memory([E1, _, _, _, E5|_]),
    episodes([weekday(monday), part_of_day(morning), kind(appears)], Es).

test(critical_class, [true(Es == [E3, E4])]) :-
    memory([_, _, E3, E4|_]),
    episodes([critical(hazard)], Es).

test(sequence_and_navigation, [true(X == [E1, E2]-E3-E1-none)]) :-
    memory([E1, E2, E3|_]),
    episode_sequence(E2, Seq),
    episode_next(E2, N),
    episode_previous(E2, P),
    (   episode_previous(E1, P0) -> X0 = P0 ; X0 = none ),
    X = Seq-N-P-X0.

test(record, [true(X == serve_tea-living_room-[E1-precedes])]) :-
    memory([E1, E2|_]),
    episode(E2, R),
    get_dict(label, R, L), get_dict(place, R, P), get_dict(connected, R, C),
    X = L-P-C.

test(expect_counts_the_earlier_followers,
     [true(F == [follow{type:serve_tea, count:1, share:1.0, delay:600.0}])]) :-
    memory([_, _, _, _, E5|_]),
    episode_expect(E5, X),
    get_dict(occurrences, X, 1),
    get_dict(follows, X, F).

test(expect_of_a_first_occurrence, [true(T-N-F == mia_visits-0-[])]) :-
    memory(Es),
    last(Es, E7),
    episode_expect(E7, X),
    get_dict(type, X, T), get_dict(occurrences, X, N), get_dict(follows, X, F).

test(retrieve_ranks_the_typed_and_most_recent_first, [true(M == E5)]) :-
    memory([_, _, _, _, E5|_]),
    episodes_retrieve([effects([at_house(jack)]), weekday(monday)], [], [match(M, _, _, _)|_]).

test(retrieve_prohibit_and_before, [true(M == E1)]) :-
    memory([E1, _, _, _, E5|_]),
    episodes_retrieve([effects([at_house(jack)])], [prohibit([E5])], [match(M, _, _, _)|_]),
    episodes_retrieve([effects([at_house(jack)])], [before(E5)], [match(M, _, _, _)|_]).

test(retrieve_leaves_no_trace, [true(N0 == N)]) :-
    memory(_),
    aggregate_all(count, memory_event(_, _, _, _, _), N0),
    episodes_retrieve([effects([at_house(jack), in_room(jack, hallway)]),
                       time('2026-03-16T09:00')], [], _),
    aggregate_all(count, memory_event(_, _, _, _, _), N).

test(bad_filter, [error(domain_error(episode_query, colour(red)))]) :-
    memory(_),
    episodes([colour(red)], _).

test(unknown_type, [error(existence_error(event_type, nope))]) :-
    memory(_),
    episodes([type(nope)], _).

test(bad_time, [error(domain_error(iso_8601_time, soon))]) :-
    memory(_),
    episodes([since(soon)], _).

test(bad_cue, [error(domain_error(cue, smell(smoke)))]) :-
    memory(_),
    episodes_retrieve([smell(smoke)], [], _).

:- end_tests(episodes).
