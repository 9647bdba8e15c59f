:- use_module(library(plunit)).
:- use_module(kb).
:- use_module(topo).

two_rooms :-
    kb_open_memory([]),
    topo_add_region(1, kitchen, 16.0, [[[0-0, 4-0, 4-4, 0-4]]]),
    % a room with a pillar (a hole)
    topo_add_region(2, hall, 15.0, [[[4-0, 8-0, 8-4, 4-4], [5-1, 6-1, 6-2, 5-2]]]),
    topo_add_door(2, 1, 4.0, 2.0, 0.9).

:- begin_tests(topo, [setup(two_rooms), cleanup(kb_close)]).

test(point_in_room, [R == 1]) :-
    topo_region_at(1.5, 2.5, R).

test(point_in_other_room, [R == 2]) :-
    topo_region_at(7.0, 3.0, R).

test(point_in_hole_is_in_no_room, [fail]) :-
    topo_region_at(5.5, 1.5, _).

test(point_outside, [fail]) :-
    topo_region_at(9.0, 1.0, _).

test(connected_both_ways, [all(R-D == [2-door(4.0, 2.0, 0.9)])]) :-
    topo_connected(1, R, D).

test(object_grounded, [R == 2]) :-
    topo_place_object(cup_1, 7.5, 0.5),
    topo_place_object(cup_1, 7.0, 1.0),
    topo_object_region(cup_1, R).

test(door_to_unknown_room, [error(existence_error(region, 9))]) :-
    topo_add_door(1, 9, 0.0, 0.0, 1.0).

test(bad_polygon, [error(domain_error(ring_of_three_or_more_points, _))]) :-
    topo_add_region(3, x, 1.0, [[[0-0, 1-1]]]).

test(duplicate_region, [error(permission_error(create, region, 1))]) :-
    topo_add_region(1, again, 1.0, [[[0-0, 1-0, 1-1]]]).

:- end_tests(topo).
