:- module(topo,
          [ topo_clear/0,
            topo_add_region/4,          % +Id, +Name, +Area, +Polygons
            topo_add_door/5,            % +Room1, +Room2, +X, +Y, +Width
            topo_region/2,              % ?Id, ?Name
            topo_region_area/2,         % ?Id, ?Area
            topo_region_polygon/2,      % ?Id, ?Polygon
            topo_connected/3,           % ?Room1, ?Room2, ?Door
            topo_region_at/3,           % +X, +Y, -Id
            topo_place_object/3,        % +Object, +X, +Y
            topo_object_region/2        % ?Object, ?Id
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(journal).

/** <module> The topological map as facts: regions, doorways, grounding

The rooms of a segmented map (pyengine.topo) are stored as facts: each room
with its name, area in square metres and polygons in map coordinates
(metres), and each pair of connected rooms with the doorway between them.
topo_region_at/3 grounds a point to the room that contains it, and
topo_object_region/2 an object placed with topo_place_object/3.  The facts
are persistent (journal.pl), so a memory keeps the map it was given.

```
?- topo_region_at(3.2, 4.5, Room), topo_region(Room, Name).
Room = 4, Name = kitchen.
```
*/

:- dynamic
    region_/3,                      % Id, Name, Area
    polygon_/2,                     % Id, Polygon: list of rings, each a list of X-Y
    door_/5,                        % Room1, Room2, X, Y, Width (Room1 < Room2)
    object_at_/3.                   % Object, X, Y

:- journal_persistent([ topo:region_/3, topo:polygon_/2, topo:door_/5,
                        topo:object_at_/3 ]).

%!  topo_clear is det.
%
%   Remove the regions and doorways of the map (placed objects stay).

topo_clear :-
    journal_transaction(
        ( forall(region_(I, N, A), journal_retract(topo:region_(I, N, A))),
          forall(polygon_(I, P), journal_retract(topo:polygon_(I, P))),
          forall(door_(A, B, X, Y, W), journal_retract(topo:door_(A, B, X, Y, W)))
        )).

%!  topo_add_region(+Id, +Name, +Area, +Polygons) is det.
%
%   Add room Id called Name, of Area square metres, covering Polygons: a
%   list of polygons, each a list of rings (the outer ring first, then its
%   holes), each ring a list of X-Y points in map coordinates.
%
%   @error permission_error(create, region, Id) if Id exists.

topo_add_region(Id, Name, Area, Polygons) :-
    must_be(positive_integer, Id),
    must_be(atom, Name),
    must_be(number, Area),
    must_be(list, Polygons),
    maplist(check_polygon, Polygons),
    (   region_(Id, _, _)
    ->  permission_error(create, region, Id)
    ;   true
    ),
    journal_transaction(
        ( journal_assert(topo:region_(Id, Name, Area)),
          forall(member(P, Polygons), journal_assert(topo:polygon_(Id, P)))
        )).

check_polygon(Rings) :-
    must_be(list, Rings),
    (   Rings = [_|_] -> true ; domain_error(polygon, Rings) ),
    maplist(check_ring, Rings).

check_ring(Ring) :-
    must_be(list, Ring),
    length(Ring, N),
    (   N >= 3 -> true ; domain_error(ring_of_three_or_more_points, Ring) ),
    maplist(check_point, Ring).

check_point(P) :-
    (   P = X-Y, number(X), number(Y)
    ->  true
    ;   type_error(point, P)
    ).

%!  topo_add_door(+Room1, +Room2, +X, +Y, +Width) is det.
%
%   Record that Room1 and Room2 are connected through a doorway at X, Y
%   (metres) of Width metres.

topo_add_door(A0, B0, X, Y, W) :-
    must_be(positive_integer, A0),
    must_be(positive_integer, B0),
    maplist([V]>>must_be(number, V), [X, Y, W]),
    (   region_(A0, _, _) -> true ; existence_error(region, A0) ),
    (   region_(B0, _, _) -> true ; existence_error(region, B0) ),
    A is min(A0, B0), B is max(A0, B0),
    journal_transaction(journal_assert(topo:door_(A, B, X, Y, W))).

%!  topo_region(?Id, ?Name) is nondet.
%
%   Id is a room of the map called Name.

topo_region(Id, Name) :-
    region_(Id, Name, _).

%!  topo_region_area(?Id, ?Area) is nondet.
%
%   Area of room Id in square metres.

topo_region_area(Id, Area) :-
    region_(Id, _, Area).

%!  topo_region_polygon(?Id, ?Polygon) is nondet.
%
%   Polygon (a list of rings of X-Y points) is part of room Id.

topo_region_polygon(Id, Polygon) :-
    polygon_(Id, Polygon).

%!  topo_connected(?Room1, ?Room2, ?Door) is nondet.
%
%   Room1 and Room2 are connected through Door = door(X, Y, Width); each
%   connection is found in both directions.

topo_connected(A, B, door(X, Y, W)) :-
    (   door_(A, B, X, Y, W)
    ;   door_(B, A, X, Y, W)
    ).

%!  topo_region_at(+X, +Y, -Id) is semidet.
%
%   Id is the room whose polygons contain the point X, Y (metres); fails if
%   the point is in no room (in a wall, outside the map).

topo_region_at(X, Y, Id) :-
    must_be(number, X),
    must_be(number, Y),
    polygon_(Id, [Outer|Holes]),
    inside(X, Y, Outer),
    \+ ( member(H, Holes), inside(X, Y, H) ),
    !.

%   Even-odd ray casting.
inside(X, Y, Ring) :-
    last(Ring, Last),
    foldl(cross(X, Y), Ring, Last-0, _-N),
    N mod 2 =:= 1.

cross(X, Y, X2-Y2, (X1-Y1)-N0, (X2-Y2)-N) :-
    (   ( Y1 > Y, Y2 =< Y ; Y1 =< Y, Y2 > Y ),
        X < (X2 - X1) * (Y - Y1) / (Y2 - Y1) + X1
    ->  N is N0 + 1
    ;   N = N0
    ).

%!  topo_place_object(+Object, +X, +Y) is det.
%
%   Record where Object was last seen (metres), replacing where it was.

topo_place_object(Object, X, Y) :-
    must_be(atom, Object),
    must_be(number, X),
    must_be(number, Y),
    journal_transaction(
        ( forall(object_at_(Object, X0, Y0), journal_retract(topo:object_at_(Object, X0, Y0))),
          journal_assert(topo:object_at_(Object, X, Y))
        )).

%!  topo_object_region(?Object, ?Id) is nondet.
%
%   Object was last seen in room Id.

topo_object_region(Object, Id) :-
    object_at_(Object, X, Y),
    topo_region_at(X, Y, Id).
