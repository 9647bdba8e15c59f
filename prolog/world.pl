:- module(world,
          [ world_add_background/1,     % +ScenarioDict
            world_observe/4,            % +Atoms, -Preconditions, -Effects, -Change
            world_holds/1,              % ?Atom
            world_bindings/1,           % -Bindings
            world_isa/2,                % +Object/Class, ?Class
            world_class/2,              % +Object, -Class
            world_lca/3,                % +Class1, +Class2, -Class
            world_superclass/2,         % +Class, -Ancestor
            world_critical/3,           % +Change, -Conclusion, -Path
            critical_priority/2,        % +Class, -Key
            world_critical_isa/2,       % ?Class, +Ancestor
            world_primary_argument/2,   % +Name/Arity, -Index
            world_robot_region/1,       % ?Region
            world_region/1,             % ?Region
            world_set_robot_region/1    % +Region
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).
:- use_module(journal).
:- use_module(rdr).

/** <module> The world model and critical states (thesis 4.2.1, 4.4.3)

The world is the set of atoms believed to hold (algorithms 15, 16 and 19).
A snapshot is applied as a whole: an observed atom replaces the held atom
with the same name, arity and primary argument; `not(Atom)` removes Atom.
The difference between the worlds before and after is the action, in the
form of algorithm 19 (with its swapped lines corrected): an atom that
started to hold is the effect P with the precondition not(P); one that
stopped holding is the precondition P with the effect not(P).

A *binding* of a critical state is Class-Atom for a critical_state(Class,
Pattern, Conditions) whose Pattern instance holds with its conditions.
world_critical/3 is checkIsCritical (algorithm 18): the RDR `critical(action)`
on the generic action frame, `if true then non_critical`, with the thesis's
two exceptions: a critical state appears; a critical state is resolved.
*/

:- dynamic
    object_/2, subclass_/2, region_/1, critical_class_/4, critical_state_/3,
    primary_/2, holds_/1, robot_region_/1.

:- journal_persistent([ world:object_/2, world:subclass_/2, world:region_/1,
                        world:critical_class_/4, world:critical_state_/3,
                        world:primary_/2, world:holds_/1, world:robot_region_/1 ]).

%!  world_add_background(+Scenario) is det.
%
%   Add the background of a scenario (as read by scenario_read/2) that is
%   not known yet: regions, objects, classes, critical classes and states,
%   primary arguments.  Make sure the checkIsCritical RDR exists.

world_add_background(S) :-
    journal_transaction(
        ( forall(member(R, S.regions), add_once(world:region_(R))),
          forall(member(O-C, S.objects), add_once(world:object_(O, C))),
          forall(member(C-P, S.subclasses), add_once(world:subclass_(C, P))),
          forall(member(CC, S.critical_classes), add_critical_class(CC)),
          forall(member(critical_state(C, P, Co), S.critical_states),
                 add_variant(world:critical_state_(C, P, Co))),
          forall(member(PI-I, S.primary_arguments), add_once(world:primary_(PI, I))),
          ensure_critical_rdr
        )).

add_once(M:F) :-
    (   M:F -> true ; journal_assert(M:F) ).

add_variant(M:F) :-
    functor(F, N, A),
    functor(G, N, A),
    (   \+ \+ ( M:G, G =@= F ) -> true ; journal_assert(M:F) ).

% the declaration order is kept as the tie-break of critical_priority/2
add_critical_class(critical_class(C, L, P)) :-
    (   critical_class_(C, _, _, _)
    ->  true
    ;   aggregate_all(count, critical_class_(_, _, _, _), K),
        journal_assert(world:critical_class_(C, L, P, K))
    ).

ensure_critical_rdr :-
    (   rdr_exists(critical(action))
    ->  true
    ;   rdr_new(critical(action), non_critical, 'checkIsCritical: actions are not critical'),
        rdr_add(critical(action), 1, [appears], critical, a_critical_state_appears, _),
        rdr_add(critical(action), 1, [resolves], critical, a_critical_state_is_resolved, _)
    ).

%!  world_holds(?Atom) is nondet.
%
%   Atom is believed to hold.

world_holds(A) :-
    holds_(A).

%!  world_robot_region(?Region) is semidet.
%
%   The region the robot was last seen in.

world_robot_region(R) :-
    robot_region_(R).

%!  world_set_robot_region(+Region) is det.
%
%   The robot is now in Region.

world_set_robot_region(R) :-
    must_be(atom, R),
    (   robot_region_(R), \+ ( robot_region_(R1), R1 \== R )
    ->  true
    ;   journal_transaction(
        ( forall(robot_region_(R0), journal_retract(world:robot_region_(R0))),
          journal_assert(world:robot_region_(R)) ))
    ).

%!  world_primary_argument(+Name/Arity, -Index) is det.
%
%   The argument that owns an atom of Name/Arity (primary_argument/2 of
%   the background, 1 by default; 0 for an atom without arguments).

world_primary_argument(Name/Arity, I) :-
    (   Arity =:= 0 -> I = 0
    ;   primary_(Name/Arity, I0) -> I = I0
    ;   I = 1
    ).

%!  world_observe(+Atoms, -Preconditions, -Effects, -Change) is det.
%
%   Apply a snapshot's observed Atoms to the world.  Preconditions and
%   Effects are the action (lists of literals P or not(P), sorted), both []
%   when nothing changed.  Change is change(BindingsBefore, BindingsAfter),
%   the critical bindings of the two worlds.

world_observe(Atoms, Pre, Eff, change(B0, B1)) :-
    must_be(list, Atoms),
    world_bindings(B0),
    foldl(observe_atom, Atoms, []-[], Added-Removed),
    sort(Added, Started),
    sort(Removed, Stopped),
    maplist([P, not(P)]>>true, Started, NotStarted),
    maplist([P, not(P)]>>true, Stopped, NotStopped),
    append(NotStarted, Stopped, Pre0), sort(Pre0, Pre),
    append(Started, NotStopped, Eff0), sort(Eff0, Eff),
    journal_transaction(
        ( forall(member(P, Stopped), journal_retract(world:holds_(P))),
          forall(member(P, Started), journal_assert(world:holds_(P))),
          world_bindings(B1)
        )).

% observe_atom(+Atom, +Added0-Removed0, -Added-Removed): the change to
% the world so far (atoms that start and stop holding), after observing
% Atom: the snapshot is applied in order, an atom replacing the held one
% with its key, and only the atoms of those keys are looked up.
observe_atom(not(A), Added0-Removed0, Added-Removed) :-
    !,
    (   selectchk(A, Added0, Added)
    ->  Removed = Removed0
    ;   holds_(A), \+ memberchk(A, Removed0)
    ->  Added = Added0, Removed = [A|Removed0]
    ;   Added = Added0, Removed = Removed0
    ).
observe_atom(A, Added0-Removed0, Added-Removed) :-
    must_be(ground, A),
    key(A, K),
    exclude(has_key(K), Added0, Added1),
    key_pattern(K, X),
    findall(X, ( holds_(X), \+ memberchk(X, Removed0) ), Held),
    append(Held, Removed0, Removed1),
    (   selectchk(A, Removed1, Removed)      % held already: it stays
    ->  Added = Added1
    ;   Removed = Removed1, Added = [A|Added1]
    ).

has_key(K, A) :-
    key(A, K).

key(A, Name/Arity-Primary) :-
    functor(A, Name, Arity),
    world_primary_argument(Name/Arity, I),
    (   I =:= 0 -> Primary = none ; arg(I, A, Primary) ).

% The most general atom with key K.
key_pattern(Name/Arity-Primary, X) :-
    functor(X, Name, Arity),
    world_primary_argument(Name/Arity, I),
    (   I =:= 0 -> true ; arg(I, X, Primary) ).

%!  world_bindings(-Bindings) is det.
%
%   The critical bindings (Class-Atom, sorted) of the current world: for
%   each critical state, the held atoms of its pattern whose conditions
%   hold (looked up by their functor, not by a scan of the world).

world_bindings(Bs) :-
    findall(C-P,
            ( critical_state_(C, P0, Conds0),
              copy_term(P0-Conds0, P-Conds),
              holds_(P),
              forall(member(Cond, Conds), condition(Cond))
            ), Bs0),
    sort(Bs0, Bs).

condition(isa(V, C)) :- !, world_isa(V, C).
condition(\+ A) :- !, \+ holds_(A).
condition(A) :- holds_(A), !.

%!  world_class(+Object, -Class) is semidet.
%
%   The class of a known object.

world_class(O, C) :-
    object_(O, C).

%!  world_isa(+ObjectOrClass, ?Class) is semidet.
%
%   An object's class, or a class itself, is Class or below it in the
%   subclass hierarchy.  Every class isa `thing`.

world_isa(X, C) :-
    (   object_(X, C0) -> true ; C0 = X ),
    class_isa(C0, C).

class_isa(C, P) :-
    class_isa(C, P, [C]).

class_isa(_, thing, _) :- !.
class_isa(C, C, _) :- !.
class_isa(C, P, Seen) :-                 % Seen: safe even on a cyclic hierarchy
    subclass_(C, X), \+ memberchk(X, Seen),
    class_isa(X, P, [X|Seen]), !.

%!  world_lca(+Class1, +Class2, -Class) is det.
%
%   The least common ancestor of two classes (`thing` when they share
%   none): the minimal generalisation of the class slot.

world_lca(A, B, C) :-
    ancestors(A, As),
    (   member(C, As), class_isa(B, C), C \== thing
    ->  true
    ;   C = thing
    ).

%!  world_superclass(+Class, -Ancestor) is nondet.
%
%   Ancestor is a proper ancestor of Class in the subclass hierarchy,
%   through every parent, nearest first (`thing` is not enumerated).

world_superclass(C, A) :-
    breadth_first([C], [C], [C|As]),
    member(A, As).

breadth_first([], Seen, Seen).
breadth_first([X|Queue], Seen0, Seen) :-
    findall(P, ( subclass_(X, P), \+ memberchk(P, Seen0) ), Ps0),
    list_to_set(Ps0, Ps),
    append(Seen0, Ps, Seen1),
    append(Queue, Ps, Queue1),
    breadth_first(Queue1, Seen1, Seen).

ancestors(C, As) :-
    ancestors(C, [C], Rev),
    reverse(Rev, As).

ancestors(C, Seen, As) :-
    (   subclass_(C, P), \+ memberchk(P, Seen)
    ->  ancestors(P, [P|Seen], As)
    ;   As = Seen
    ).

%!  world_critical(+Change, -Conclusion, -Path) is det.
%
%   checkIsCritical: Conclusion is `critical` or `non_critical`, from the
%   RDR on the generic action frame; Path the rules reached.

world_critical(Change, Concl, Path) :-
    rdr_eval(critical(action), critical_holds, Change, Concl, Path).

critical_holds(change(B0, B1), appears) :-
    ord_subtract(B1, B0, New), New \== [].
critical_holds(change(B0, B1), resolves) :-
    ord_subtract(B0, B1, Gone), Gone \== [].

%!  world_critical_isa(?Class, +Ancestor) is nondet.
%
%   Class is the critical class Ancestor or one below it in the hierarchy
%   of critical-state types (critical_class/3 of the background).  An
%   Ancestor the background does not declare is only itself.

world_critical_isa(C, A) :-
    must_be(atom, A),
    (   C = A
    ;   critical_class_(C1, _, A, _),
        world_critical_isa(C, C1)
    ).

%!  world_region(?Region) is nondet.
%
%   Region is a region the background names (region/1 of a scenario).

world_region(R) :-
    region_(R).

%!  critical_priority(+Class, -Key) is det.
%
%   Key orders critical classes by significance (4.4.3.3): the levels and
%   declaration order from the top class down, so that a parent's members
%   come before its children's and lower levels (more significant) first.

critical_priority(C, Key) :-
    class_path(C, Path),
    Key = Path.

class_path(C, Path) :-
    (   critical_class_(C, L, P, Order)
    ->  (   P == none
        ->  Path = [L-Order]
        ;   class_path(P, Up),
            append(Up, [L-Order], Path)
        )
    ;   Path = [999-999]
    ).
