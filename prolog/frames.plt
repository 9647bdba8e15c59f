:- use_module(library(plunit)).
:- use_module(kb).
:- use_module(frames).
:- use_module(ontology).

fresh :- kb_open_memory([]).

% Figure 4.2: a person with if_new, if_needed and default procedures.
person_frames :-
    fresh,
    frame_define(person, [object],
                 [ name-[if_new([_, V]>>(V = 'Jane Doe'))],
                   year_of_birth-[type(integer)],
                   age-[if_needed(age_of)],
                   species-[default(human)]
                 ]).

age_of(P, Age) :-
    frame_values(P, year_of_birth, [Y]),
    Age is 2020 - Y.

:- begin_tests(frames).

test(if_new_initialises_slot, [setup(person_frames), cleanup(kb_close), N == 'Jane Doe']) :-
    frame_new(person, jane, []),
    frame_get(jane, name, N).

test(if_new_does_not_override_given_value, [setup(person_frames), cleanup(kb_close), N == 'Tom']) :-
    frame_new(person, tom, [name='Tom']),
    frame_get(tom, name, N).

test(if_needed_computes_on_demand, [setup(person_frames), cleanup(kb_close), A == 30]) :-
    frame_new(person, jane, [year_of_birth=1990]),
    frame_get(jane, age, A),
    \+ frames:value_(jane, age, _).

test(default_when_nothing_stored, [setup(person_frames), cleanup(kb_close), S == human]) :-
    frame_new(person, jane, []),
    frame_get(jane, species, S).

% every location_X is a computed frame (the location of room X): a new
% instance of location cannot take such a name, and gets one
test(an_instance_of_a_computed_generic_gets_a_name, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(location, L1, [room_name=kitchen]),
    frame_new(location, L2, [room_name=hallway]),
    L1 \== L2,
    frame_get(L1, room_name, kitchen),
    frame_get(L2, room_name, hallway),
    \+ frame_computed(L1).

test(no_instance_name_is_free, [setup(fresh), cleanup(kb_close),
                                error(domain_error(generic_whose_instance_names_are_computed,
                                                   location_))]) :-
    frame_define(location_, [location], []),
    frame_new(location_, _, []).

test(inherits_slot_values_from_generic, [setup(fresh), cleanup(kb_close), C == fruit]) :-
    frame_define(fruit, [object], []),
    frame_put(fruit, class, fruit),
    frame_define(banana, [fruit], []),
    frame_new(banana, b1, []),
    frame_get(b1, class, C).

test(own_value_overrides_inherited, [setup(fresh), cleanup(kb_close), C == plantain]) :-
    frame_define(fruit, [object], []),
    frame_put(fruit, class, fruit),
    frame_new(fruit, f1, [class=plantain]),
    frame_get(f1, class, C).

test(multiple_parents_inherit_in_order, [setup(fresh), cleanup(kb_close), Cs == [red, sweet]]) :-
    frame_define(a, [], [colour, taste]),
    frame_define(b, [], [colour]),
    frame_put(a, colour, red),
    frame_put(b, colour, blue),
    frame_define(b2, [b], [taste]),
    frame_put(b2, taste, sweet),
    frame_define(c, [b2, a], []),
    frame_get(c, colour, C1), frame_get(c, taste, C2),
    Cs0 = [C1, C2],
    % b2 comes first but has no colour: b (its parent) is searched before a
    Cs0 == [blue, sweet],
    frame_define(d, [a, b2], []),
    frame_get(d, colour, D1), frame_get(d, taste, D2),
    Cs = [D1, D2].

test(ancestors_depth_first_each_once, [setup(fresh), cleanup(kb_close), As == [b, a, c]]) :-
    frame_define(a, [], []),
    frame_define(b, [a], []),
    frame_define(c, [a], []),
    frame_define(d, [b, c], []),
    frame_ancestors(d, As).

test(single_valued_put_replaces, [setup(fresh), cleanup(kb_close), Vs == [green]]) :-
    frame_define(thing, [], [colour]),
    frame_new(thing, t, [colour=red]),
    frame_put(t, colour, green),
    frame_values(t, colour, Vs).

test(multivalued_put_adds_alternatives, [setup(fresh), cleanup(kb_close), Vs == [whisky, beer]]) :-
    frame_define(visit, [], [drinks-[multivalued]]),
    frame_new(visit, v, [drinks=[whisky]]),
    frame_put(v, drinks, beer),
    frame_put(v, drinks, whisky),
    frame_values(v, drinks, Vs).

test(list_in_single_valued_slot_is_one_value, [setup(fresh), cleanup(kb_close), Vs == [[whisky, beer]]]) :-
    frame_define(visit, [], [drinks]),
    frame_new(visit, v, [drinks=[whisky, beer]]),
    frame_values(v, drinks, Vs).

% Section 5.2.4: whisky or beer.  Items of a multivalued slot are
% alternatives; a list held as a single value is a conjunction.
test(multivalued_items_are_alternatives) :-
    values_match(true, [whisky, beer], [beer]),
    values_match(true, [whisky, beer], [water, whisky]),
    \+ values_match(true, [whisky, beer], [water]).

test(single_list_is_conjunction) :-
    values_match(false, [[whisky, beer]], [[beer, whisky]]),
    \+ values_match(false, [[whisky, beer]], [[beer]]),
    \+ values_match(false, [[whisky, beer]], [[beer, whisky, water]]).

test(empty_slots_match_only_empty) :-
    values_match(true, [], []),
    values_match(false, [], []),
    \+ values_match(true, [a], []),
    \+ values_match(false, [], [a]).

test(nested_values_create_instances, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(event, e, [action=new(action, [name=sit_down])]),
    frame_get(e, action, A),
    A == e_action,
    frame_kind(A, instance),
    frame_get(A, name, sit_down).

% Algorithm 14 on a nested event: every instance in the event gets a
% generic subclass of its own parent, holding the instance's values.
nested_event(E) :-
    fresh,
    frame_new(time, t1, [weekday=monday, part_of_day=morning]),
    frame_new(event, E,
              [ start_time=t1,
                action=new(action,
                           [ name=visit,
                             preconditions=[new(predicate, [name=at, arity=2, arguments=[jack, door]])],
                             effects=[new(predicate, [name=at, arity=2, arguments=[jack, kitchen]]),
                                      new(predicate, [name=sitting, arity=1, arguments=[jack]])]
                           ])
              ]).

test(subclass_mirrors_nested_event, [setup(nested_event(e)), cleanup(kb_close)]) :-
    frame_subclass(e, jack_visits, G),
    G == jack_visits,
    frame_kind(G, generic),
    frame_parents(G, [event]),
    frame_origin(G, e),
    frame_get(G, start_time, T),
    frame_kind(T, generic), frame_parents(T, [time]),
    frame_get(T, weekday, monday),
    frame_get(G, action, A),
    frame_parents(A, [action]),
    frame_values(A, effects, Effects),
    length(Effects, 2),
    forall(member(P, Effects), ( frame_kind(P, generic), frame_parents(P, [predicate]) )),
    frame_values(A, preconditions, [Pre]),
    frame_get(Pre, arguments, [jack, door]).

test(subclass_keeps_the_instance, [setup(nested_event(e)), cleanup(kb_close)]) :-
    frame_subclass(e, jack_visits, _),
    frame_kind(e, instance),
    frame_parents(e, [event]).

test(subclass_instances_inherit_values, [setup(nested_event(e)), cleanup(kb_close), W == monday]) :-
    frame_subclass(e, jack_visits, G),
    frame_new(G, later, []),
    frame_get(later, start_time, T),
    frame_get(T, weekday, W).

% One instance in two slots gets a generic copy in each, so that
% generalising the one leaves the other alone.
test(subclass_copies_shared_instance_per_slot, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(time, t, [hour=9]),
    frame_new(event, e, [start_time=t, end_time=t]),
    frame_subclass(e, ev, G),
    frame_get(G, start_time, T1),
    frame_get(G, end_time, T2),
    T1 \== T2,
    frame_origin(T1, t), frame_origin(T2, t).

% A computed frame (frames:computed_frame/3) reads as any instance and
% cannot be changed.
:- multifile frames:computed_frame/3.
frames:computed_frame(F, time, [hour=H]) :-
    atom_concat(hour_, A, F), atom_number(A, H), integer(H).

test(computed_frame_reads_as_instance, [setup(fresh), cleanup(kb_close)]) :-
    frame_exists(hour_9),
    frame_kind(hour_9, instance),
    frame_parents(hour_9, [time]),
    frame_get(hour_9, hour, 9),
    frame_new(event, e, [start_time=hour_9]),
    frame_subclass(e, ev, G),
    frame_get(G, start_time, T),
    frame_kind(T, generic),
    frame_get(T, hour, 9).

test(computed_frame_cannot_change, [setup(fresh), cleanup(kb_close),
                                    error(permission_error(modify, computed_frame, hour_9))]) :-
    frame_put(hour_9, hour, 10).

test(subclass_fresh_name_when_taken, [setup(nested_event(e)), cleanup(kb_close)]) :-
    frame_subclass(e, jack_visits, G1),
    frame_subclass(e, jack_visits, G2),
    G1 == jack_visits, G2 == jack_visits_2.

test(describe_shows_sources, [setup(person_frames), cleanup(kb_close)]) :-
    frame_new(person, jane, []),
    frame_describe(jane, frame(jane, instance, [person], Slots)),
    memberchk(slot(name, false, person, _, ['Jane Doe'], own), Slots),
    memberchk(slot(species, false, person, _, [human], default), Slots),
    memberchk(slot(age, false, person, _, [], if_needed), Slots),
    memberchk(slot(class, false, object, _, [], none), Slots).

test(delete_refuses_referenced_frame, [setup(fresh), cleanup(kb_close),
                                       error(permission_error(delete, frame, t))]) :-
    frame_new(time, t, []),
    frame_new(event, _, [start_time=t]),
    frame_delete(t).

test(delete_removes_frame, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(time, t, [hour=3]),
    frame_delete(t),
    \+ frame_exists(t),
    \+ frames:value_(t, _, _).

% Errors: ISO error terms.

test(unknown_frame, [setup(fresh), cleanup(kb_close), error(existence_error(frame, glass))]) :-
    frame_get(glass, colour, _).

test(unknown_slot, [setup(fresh), cleanup(kb_close), error(existence_error(slot, colour))]) :-
    frame_get(event, colour, _).

test(unknown_slot_on_put, [setup(fresh), cleanup(kb_close), error(existence_error(slot, colour))]) :-
    frame_new(time, t, []),
    frame_put(t, colour, red).

test(isa_cycle, [setup(fresh), cleanup(kb_close), error(domain_error(acyclic_isa, a-c))]) :-
    frame_define(a, [], []),
    frame_define(b, [a], []),
    frame_define(c, [b], []),
    frame_add_parent(a, c).

test(isa_self_cycle, [setup(fresh), cleanup(kb_close), error(domain_error(acyclic_isa, a-a))]) :-
    frame_define(a, [], []),
    frame_add_parent(a, a).

test(non_ground_value, [setup(fresh), cleanup(kb_close), error(instantiation_error)]) :-
    frame_new(time, t, []),
    frame_put(t, hour, _).

test(non_ground_value_inside, [setup(fresh), cleanup(kb_close), error(instantiation_error)]) :-
    frame_define(thing, [], [pair]),
    frame_new(thing, t, [pair=f(a, _)]).

test(value_out_of_range, [setup(fresh), cleanup(kb_close), error(domain_error(between(0, 23), 25))]) :-
    frame_new(time, _, [hour=25]).

test(value_not_in_set, [setup(fresh), cleanup(kb_close), error(domain_error(_, funday))]) :-
    frame_new(time, _, [weekday=funday]).

test(frame_slot_wrong_type, [setup(fresh), cleanup(kb_close), error(type_error(action, t))]) :-
    frame_new(time, t, []),
    frame_new(event, _, [action=t]).

test(duplicate_frame, [setup(fresh), cleanup(kb_close), error(permission_error(create, frame, event))]) :-
    frame_define(event, [], []).

test(instance_as_parent, [setup(fresh), cleanup(kb_close), error(type_error(generic_frame, t))]) :-
    frame_new(time, t, []),
    frame_define(x, [t], []).

test(bad_facet, [setup(fresh), cleanup(kb_close), error(domain_error(slot_facet, colourful))]) :-
    frame_define(x, [], [a-[colourful]]).

test(multivalued_needs_list, [setup(fresh), cleanup(kb_close), error(type_error(list, beer))]) :-
    frame_define(visit, [], [drinks-[multivalued]]),
    frame_new(visit, _, [drinks=beer]).

% The caches of frames.pl: what a change shows at once, what changes the
% generation and what does not.
test(cached_values_follow_a_put, [setup(fresh), cleanup(kb_close), [V1, V2] == [[red], [green]]]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frame_values(a1, colour, V1),
    frame_put(a1, colour, green),
    frame_values(a1, colour, V2).

test(cached_inherited_values_follow_the_parent, [setup(fresh), cleanup(kb_close), [V1, V2] == [[red], [green]]]) :-
    frame_define(apple, [object], [colour]),
    frame_put(apple, colour, red),
    frame_new(apple, a1, []),
    frame_values(a1, colour, V1),
    frame_set(apple, colour, [green]),
    frame_values(a1, colour, V2).

test(cached_values_roll_back_with_a_transaction, [setup(fresh), cleanup(kb_close), [V1, V2] == [[green], [red]]]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frame_values(a1, colour, _),
    catch(journal_transaction(( frame_put(a1, colour, green),
                                frame_values(a1, colour, Vs),
                                throw(undo(Vs)) )), undo(V1), true),
    frame_values(a1, colour, V2).

% a write, then a call that fails in its own transaction after reading:
% the cache must not go back to the values before the write
test(cached_values_after_a_failed_call, [setup(fresh), cleanup(kb_close), V == [green]]) :-
    frame_define(apple, [object], [colour, n-[type(integer)]]),
    frame_new(apple, a1, [colour=red]),
    frame_values(a1, colour, _),
    frame_put(a1, colour, green),
    catch(frame_put(a1, n, notanint), error(type_error(_, _), _), true),
    frame_values(a1, colour, V).

% a value cached of a frame two levels below the one that changes
test(cached_values_follow_a_grandparent, [setup(fresh), cleanup(kb_close), [V1, V2] == [[red], [green]]]) :-
    frame_define(fruit, [object], [colour]),
    frame_define(apple, [fruit], []),
    frame_put(fruit, colour, red),
    frame_new(apple, a1, []),
    frame_values(a1, colour, V1),
    frame_put(fruit, colour, green),
    frame_values(a1, colour, V2).

% a change of one frame's values leaves what is cached of the others:
% the values generation stays, the frame's own stamp moves on
test(a_change_keeps_the_values_of_other_frames, [setup(fresh), cleanup(kb_close),
                                                 [G1, V1, V2] == [G0, [red], [blue]]]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frame_new(apple, a2, [colour=red]),
    frame_values(a1, colour, _),
    frames:values_generation(G0),
    frame_put(a2, colour, blue),
    frames:values_generation(G1),
    frame_values(a1, colour, V1),
    frame_values(a2, colour, V2).

test(new_instance_keeps_the_generation, [setup(fresh), cleanup(kb_close), G1 == G0]) :-
    frame_define(apple, [object], [colour]),
    frames_generation(G0),
    frame_new(apple, _, [colour=red]),
    frames_generation(G1).

test(put_changes_the_generation, [setup(fresh), cleanup(kb_close), true(G1 > G0)]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frames_generation(G0),
    frame_put(a1, colour, green),
    frames_generation(G1).

test(set_to_the_same_values_keeps_the_generation, [setup(fresh), cleanup(kb_close), G1 == G0]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frames_generation(G0),
    frame_set(a1, colour, [red]),
    frame_put(a1, colour, red),
    frames_generation(G1).

test(slot_values_of_a_missing_slot, [setup(fresh), cleanup(kb_close), [V1, V2] == [[], [red]]]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frame_slot_values(a1, taste, V1),
    frame_slot_values(a1, colour, V2),
    catch(frame_values(a1, taste, _), error(existence_error(slot, taste), _), true).

test(slot_values_of_a_missing_frame, [setup(fresh), cleanup(kb_close), error(existence_error(frame, nope))]) :-
    frame_slot_values(nope, colour, _).

test(put_of_unbound_value, [setup(fresh), cleanup(kb_close), error(instantiation_error)]) :-
    frame_define(apple, [object], [colour]),
    frame_new(apple, a1, [colour=red]),
    frame_put(a1, colour, _).

:- end_tests(frames).
