:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(kb).
:- use_module(world).

background :-
    kb_open_memory([]),
    world_add_background(scenario{
        regions:[kitchen], objects:[g1-glass, a1-apple, jack-friend, cup1-cup, floor-floor, t-table],
        subclasses:[apple-fruit, friend-person],
        critical_classes:[critical_class(hazard, 1, none), critical_class(trip_hazard, 1, hazard),
                          critical_class(hospitality, 2, none)],
        critical_states:[critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]),
                         critical_state(trip_hazard, on(F, floor), [isa(F, fruit)]),
                         critical_state(hospitality, at_house(P), [isa(P, friend), \+ holding(P, _)])],
        primary_arguments:[holding/2-1]}).

:- begin_tests(world, [setup(background), cleanup(kb_close)]).

test(observed_atom_replaces_by_primary_argument) :-
    world_observe([on(g1, t)], _, _, _),
    world_observe([on(g1, floor)], Pre, Eff, _),
    \+ world_holds(on(g1, t)),
    world_holds(on(g1, floor)),
    % algorithm 19 (lines 11-12 corrected): the old atom is a precondition
    % and its negation an effect; the new atom an effect, its negation a
    % precondition
    Pre == [not(on(g1, floor)), on(g1, t)],
    Eff == [not(on(g1, t)), on(g1, floor)].

test(not_removes, [Eff == [not(on(g1, floor))]]) :-
    world_observe([not(on(g1, floor))], _, Eff, _),
    \+ world_holds(on(g1, floor)).

test(unchanged_snapshot_is_no_action, [Pre-Eff == []-[]]) :-
    world_observe([on(g1, t)], _, _, _),
    world_observe([on(g1, t)], Pre, Eff, _).

test(binding_appears_then_resolves) :-
    world_observe([on(g1, t)], _, _, _),
    world_observe([on(g1, floor), broken(g1)], _, _, C1),
    C1 = change([], [hazard-on(g1, floor)]),
    world_critical(C1, critical, [1, 2]),
    world_observe([not(on(g1, floor))], _, _, C2),
    C2 = change([hazard-on(g1, floor)], []),
    world_critical(C2, critical, [1, 3]).

test(negated_condition_checked_in_the_same_world) :-
    world_observe([at_house(jack)], _, _, change([], [hospitality-at_house(jack)])),
    world_observe([holding(jack, cup1)], _, _, change([hospitality-at_house(jack)], [])).

test(non_critical_change, [K == non_critical]) :-
    world_observe([on(cup1, t)], _, _, C),
    world_critical(C, K, _).

test(isa_follows_subclasses) :-
    world_isa(a1, fruit), world_isa(apple, fruit), \+ world_isa(g1, fruit),
    world_lca(apple, fruit, fruit), world_lca(glass, apple, thing).

% 4.4.3.3: a parent's members before its children's, lower levels first.
test(priority_of_critical_classes) :-
    critical_priority(hazard, H), critical_priority(trip_hazard, T),
    critical_priority(hospitality, P),
    msort([P, T, H], [H, T, P]).

:- end_tests(world).
