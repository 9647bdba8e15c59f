% The generic frames of section 4.2.3 of the thesis, the core of every
% event.  Loaded at every start; extend it with a file of your own in the
% same format (see prolog/ontology.pl).

generic(object, [],
        [ name-[type(atom), doc("the individual, e.g. glass_one")],
          class-[type(atom), doc("its class, e.g. glass")]
        ]).

generic(predicate, [],
        [ name-[type(atom)],
          arity-[type(nonneg)],
          arguments-[type(list), doc("the arguments in order: one value, a conjunction")],
          negated-[one_of([true, false]),
                   doc("true for not(P), a precondition or effect that P stopped holding")]
        ]).

generic(action, [],
        [ name-[type(atom)],
          parameters-[multivalued],
          preconditions-[multivalued, type(predicate)],
          effects-[multivalued, type(predicate)]
        ]).

generic(time, [],
        [ year-[type(integer)],
          month-[type(between(1, 12))],
          day-[type(between(1, 31))],
          weekday-[one_of([monday, tuesday, wednesday, thursday, friday,
                           saturday, sunday])],
          hour-[type(between(0, 23))],
          minute-[type(between(0, 59))],
          part_of_day-[one_of([morning, afternoon, evening, night])]
        ]).

generic(location, [],
        [ room_name-[type(atom)]
        ]).

generic(temporal_relation, [],
        [ relation-[one_of([ precedes, meets, overlaps, finished_by, contains,
                             starts, equals, started_by, during, finishes,
                             overlapped_by, met_by, preceded_by ])]
        ]).

generic(event, [],
        [ action-[type(action)],
          start_time-[type(time)],
          end_time-[type(time)],
          start_location-[type(location)],
          end_location-[type(location)],
          other_information-[multivalued, type(frame),
                             doc("references to any other information observed")],
          connected_events-[multivalued, type(connected_event)]
        ]).

generic(connected_event, [],
        [ event-[type(event)],
          temporal_relation-[type(temporal_relation)]
        ]).
