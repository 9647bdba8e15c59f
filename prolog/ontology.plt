:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(kb).
:- use_module(frames).
:- use_module(ontology).

write_file(Text, File) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S).

:- begin_tests(ontology).

test(core_frames_of_section_4_2_3, [setup(kb_open_memory([])), cleanup(kb_close)]) :-
    forall(member(F, [event, action, predicate, object, time, location,
                      connected_event, temporal_relation]),
           frame_kind(F, generic)),
    frame_slot_names(time, TimeSlots),
    TimeSlots == [year, month, day, weekday, hour, minute, part_of_day],
    frame_slot_names(event, EventSlots),
    EventSlots == [action, start_time, end_time, start_location, end_location,
                   other_information, connected_events],
    frame_slot_names(action, [name, parameters, preconditions, effects]),
    frame_slot_names(predicate, [name, arity, arguments, negated]),
    frame_slot_names(object, [name, class]),
    frame_slot_names(location, [room_name]),
    frame_slot_names(connected_event, [event, temporal_relation]).

test(temporal_relation_has_allens_13, [setup(kb_open_memory([])), cleanup(kb_close)]) :-
    frame_slot(temporal_relation, relation, Facets),
    memberchk(one_of(Rs), Facets),
    allen_relations(All),
    msort(Rs, S), msort(All, S),
    length(Rs, 13).

test(user_ontology_extends, [cleanup(kb_close)]) :-
    write_file("generic(drink, [object], [volume-[type(number)]]).\n\c
                instance(beer, drink, [class=beer, volume=0.5]).\n", F),
    kb_open_memory([ontology([F])]),
    frame_isa(beer, object),
    frame_get(beer, volume, 0.5).

test(malformed_term_names_line, [cleanup(kb_close),
        error(domain_error(ontology_term, foo(bar)), file(_, 2, _, _))]) :-
    write_file("generic(drink, [object], []).\nfoo(bar).\n", F),
    kb_open_memory([ontology([F])]).

test(syntax_error_in_ontology, [cleanup(kb_close), error(syntax_error(_))]) :-
    write_file("generic(drink, [object] []).\n", F),
    kb_open_memory([ontology([F])]).

test(bad_frame_in_ontology_names_line, [cleanup(kb_close),
        error(existence_error(frame, nothing), file(_, 1, _, _))]) :-
    write_file("generic(drink, [nothing], []).\n", F),
    kb_open_memory([ontology([F])]).

test(failed_ontology_adds_nothing, [cleanup(kb_close)]) :-
    write_file("generic(drink, [object], []).\ngeneric(x, [nope], []).\n", F),
    kb_open_memory([]),
    catch(ontology_load(F), _, true),
    \+ frame_exists(drink).

test(allen_all_thirteen) :-
    findall(R, ( member(I1-I2, [ interval(1,2)-interval(3,4), interval(1,3)-interval(3,4),
                                 interval(1,3)-interval(2,4), interval(1,4)-interval(2,4),
                                 interval(1,4)-interval(2,3), interval(1,2)-interval(1,4),
                                 interval(1,4)-interval(1,4), interval(1,4)-interval(1,2),
                                 interval(2,3)-interval(1,4), interval(2,4)-interval(1,4),
                                 interval(2,4)-interval(1,3), interval(3,4)-interval(1,3),
                                 interval(3,4)-interval(1,2) ]),
                 allen_relation(I1, I2, R) ), Rs),
    allen_relations(Rs).

test(allen_inverse) :-
    forall(( between(0, 4, S1), between(S1, 4, E1), between(0, 4, S2), between(S2, 4, E2) ),
           ( allen_relation(interval(S1,E1), interval(S2,E2), R),
             allen_relation(interval(S2,E2), interval(S1,E1), Inv),
             inverse(R, Inv) )).

inverse(precedes, preceded_by).  inverse(preceded_by, precedes).
inverse(meets, met_by).          inverse(met_by, meets).
inverse(overlaps, overlapped_by). inverse(overlapped_by, overlaps).
inverse(finished_by, finishes).  inverse(finishes, finished_by).
inverse(contains, during).       inverse(during, contains).
inverse(starts, started_by).     inverse(started_by, starts).
inverse(equals, equals).

test(allen_bad_interval, [error(domain_error(interval, _))]) :-
    allen_relation(interval(3, 1), interval(0, 1), _).

:- end_tests(ontology).
