:- module(scenario,
          [ scenario_read/2,            % +File, -Scenario
            time_stamp/2,               % +IsoAtom, -Seconds
            observed_atom/1             % @Term
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(dcg/basics), []).
:- use_module(text_input).

/** <module> Reading scenario files (../shared/scenarios/FORMAT.md)

A scenario is read term by term with read_term/3 and never consulted:
nothing in it is called.  The whole file is checked before anything is
returned; anything outside the format raises an error whose context names
the file and line:

  - text that is no UTF-8, a comment, quoted atom or string never
    closed, a term nested deeper than 1,000, a syntax error
    (text_input_read/2);
  - an unknown clause, or a known one with arguments of the wrong kind
    (domain_error(scenario_clause, Clause)); the arguments of an observed
    atom are atoms (object ids, classes, places: nothing else is in the
    format's ground atoms);
  - background after the first snapshot;
  - a snapshot earlier than the one before it (domain_error(time_order, ...));
  - a label naming no snapshot (existence_error(snapshot, Time)).

The result is a dict:

```
scenario{name:N, description:D, regions:Rs, objects:[Id-Class,...],
         subclasses:[C-P,...], critical_classes:[critical_class(C,L,P),...],
         critical_states:[critical_state(C,Pattern,Conds),...],
         primary_arguments:[Name/Arity-Index,...],
         steps:[snapshot(Line,Time,Seconds,Region,Atoms) | label(Line,Time,Type)]}
```
*/

%!  scenario_read(+File, -Scenario) is det.
%
%   Read and check the scenario File (see the module documentation).

scenario_read(File, Scenario) :-
    must_be(atom, File),
    (   exists_file(File)
    ->  true
    ;   existence_error(scenario_file, File)
    ),
    text_input_read(File, Clauses),
    build(Clauses, File, Scenario).

in_file(File, Line, Formal) :-
    throw(error(Formal, file(File, Line, -1, _))).

build(Clauses, File, Scenario) :-
    foldl(clause_(File), Clauses, s(none, "", [], [], [], [], [], [], [], background), S),
    S = s(Name, Desc, Rs, Os, Ss, CCs, CSs, PAs, Steps0, _),
    reverse(Steps0, Steps),
    check_background_meaning(Clauses, File),
    check_labels(Steps, File),
    Scenario = scenario{name:Name, description:Desc, regions:Rs, objects:Os,
                        subclasses:Ss, critical_classes:CCs, critical_states:CSs,
                        primary_arguments:PAs, steps:Steps}.

clause_(File, Line-T, S0, S) :-
    (   var(T)
    ->  in_file(File, Line, instantiation_error)
    ;   background(T)
    ->  (   arg(10, S0, background)
        ->  (   check_background(T)
            ->  add_background(T, S0, S)
            ;   in_file(File, Line, domain_error(scenario_clause, T))
            )
        ;   in_file(File, Line, permission_error(declare, background_after_snapshot, T))
        )
    ;   T = snapshot(Time, Region, Atoms)
    ->  (   atom(Time), time_stamp(Time, Secs), atom(Region), is_list(Atoms),
            ground(Atoms), maplist(observed_atom, Atoms)
        ->  true
        ;   in_file(File, Line, domain_error(scenario_clause, T))
        ),
        last_time(S0, Prev),
        (   Secs >= Prev
        ->  true
        ;   in_file(File, Line, domain_error(time_order, Time))
        ),
        S0 = s(N, D, Rs, Os, Ss, CCs, CSs, PAs, Steps, _),
        S = s(N, D, Rs, Os, Ss, CCs, CSs, PAs, [snapshot(Line, Time, Secs, Region, Atoms)|Steps], observations)
    ;   T = label(Time, Type)
    ->  (   atom(Time), atom(Type)
        ->  true
        ;   in_file(File, Line, domain_error(scenario_clause, T))
        ),
        S0 = s(N, D, Rs, Os, Ss, CCs, CSs, PAs, Steps, Phase),
        S = s(N, D, Rs, Os, Ss, CCs, CSs, PAs, [label(Line, Time, Type)|Steps], Phase)
    ;   in_file(File, Line, domain_error(scenario_clause, T))
    ).

background(scenario(_, _)).
background(region(_)).
background(object(_, _)).
background(subclass(_, _)).
background(critical_class(_, _, _)).
background(critical_state(_, _, _)).
background(primary_argument(_, _)).

check_background(scenario(N, D)) :- atom(N), ( string(D) ; atom(D) ).
check_background(region(R)) :- atom(R).
check_background(object(I, C)) :- atom(I), atom(C).
check_background(subclass(C, P)) :- atom(C), atom(P).
check_background(critical_class(C, L, P)) :- atom(C), integer(L), L >= 1, atom(P).
check_background(critical_state(C, Pattern, Conds)) :-
    atom(C), callable(Pattern), is_list(Conds), maplist(condition, Conds).
check_background(primary_argument(Name/Arity, Index)) :-
    atom(Name), integer(Arity), Arity >= 1, integer(Index), between(1, Arity, Index).

condition(C) :- var(C), !, fail.
condition(isa(V, C)) :- !, var(V), atom(C).
condition(\+ A) :- !, callable(A).
condition(A) :- callable(A).

%!  observed_atom(@Term) is semidet.
%
%   True when Term is what a snapshot may observe: a ground atom of the
%   world (a name, or a name with atoms as arguments), or not(Atom) for
%   one that stopped holding.

observed_atom(not(A)) :- !, ground_atom(A), \+ A = not(_).
observed_atom(A) :- ground_atom(A).

% a ground atom of the world: a name, or a name with atoms as arguments
ground_atom(A) :- atom(A), !.
ground_atom(A) :-
    compound(A),
    compound_name_arguments(A, _, Args),
    maplist(atom, Args).

add_background(scenario(N, D0), s(_, _, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P)) :-
    ( string(D0) -> D = D0 ; atom_string(D0, D) ).
add_background(region(R), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs1, Os, Ss, CCs, CSs, PAs, St, P)) :- append(Rs, [R], Rs1).
add_background(object(I, C), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os1, Ss, CCs, CSs, PAs, St, P)) :- append(Os, [I-C], Os1).
add_background(subclass(C, Pa), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os, Ss1, CCs, CSs, PAs, St, P)) :- append(Ss, [C-Pa], Ss1).
add_background(critical_class(C, L, Pa), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os, Ss, CCs1, CSs, PAs, St, P)) :- append(CCs, [critical_class(C, L, Pa)], CCs1).
add_background(critical_state(C, Pat, Co), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os, Ss, CCs, CSs1, PAs, St, P)) :- append(CSs, [critical_state(C, Pat, Co)], CSs1).
add_background(primary_argument(PI, I), s(N, D, Rs, Os, Ss, CCs, CSs, PAs, St, P),
               s(N, D, Rs, Os, Ss, CCs, CSs, PAs1, St, P)) :- append(PAs, [PI-I], PAs1).

%   The background must make sense as a whole: one class per object, no
%   cycle in the class hierarchy, critical classes declared once, with
%   declared parents, and critical states of declared classes.

check_background_meaning(Clauses, File) :-
    forall(( nth1(I, Clauses, Line-object(O, C)),
             nth1(J, Clauses, _-object(O, C2)), J < I, C2 \== C ),
           in_file(File, Line, domain_error(one_class_per_object, object(O, C)))),
    findall(C-P, member(_-subclass(C, P), Clauses), Edges),
    forall(( member(Line-subclass(C, P), Clauses), reaches(Edges, P, C, [P]) ),
           in_file(File, Line, domain_error(acyclic_subclass, subclass(C, P)))),
    forall(( nth1(I, Clauses, Line-critical_class(C, L, P)),
             nth1(J, Clauses, _-critical_class(C, L2, P2)), J < I, L2-P2 \== L-P ),
           in_file(File, Line, permission_error(redeclare, critical_class, C))),
    forall(( member(Line-critical_class(C, _, P), Clauses), P \== none,
             \+ memberchk(_-critical_class(P, _, _), Clauses) ),
           in_file(File, Line, existence_error(critical_class, P))),
    forall(( member(Line-critical_state(C, _, _), Clauses),
             \+ memberchk(_-critical_class(C, _, _), Clauses) ),
           in_file(File, Line, existence_error(critical_class, C))),
    findall(C-P, member(_-critical_class(C, _, P), Clauses), CEdges),
    forall(( member(Line-critical_class(C, _, P), Clauses), P \== none,
             reaches(CEdges, P, C, [P]) ),
           in_file(File, Line, domain_error(acyclic_critical_class, critical_class(C, P)))).

% reaches(+Edges, +From, +To, +Seen): To is From or above it
reaches(_, X, X, _) :- !.
reaches(Edges, X, Y, Seen) :-
    member(X-Z, Edges), \+ memberchk(Z, Seen),
    reaches(Edges, Z, Y, [Z|Seen]), !.

last_time(s(_, _, _, _, _, _, _, _, Steps, _), T) :-
    (   member(snapshot(_, _, T0, _, _), Steps)
    ->  T = T0
    ;   T = -inf
    ).

% A label names a snapshot before it, and a snapshot has one label.
check_labels(Steps, File) :-
    findall(T, member(snapshot(_, T, _, _, _), Steps), Times),
    forall(nth1(I, Steps, label(Line, T, _)),
           (   memberchk(T, Times)
           ->  (   nth1(J, Steps, snapshot(_, T, _, _, _)), J < I
               ->  true
               ;   in_file(File, Line, permission_error(label, snapshot_not_yet_seen, T))
               ),
               (   nth1(K, Steps, label(_, T, _)), K < I
               ->  in_file(File, Line, permission_error(label, snapshot_labelled_twice, T))
               ;   true
               )
           ;   in_file(File, Line, existence_error(snapshot, T))
           )).

%!  time_stamp(+Iso, -Seconds) is semidet.
%
%   Seconds since the epoch of the local ISO 8601 time Iso
%   ('2026-03-02T08:40:00'), read as UTC so that weekdays and hours are the
%   local ones.  Fails if Iso is not such a time.

time_stamp(Iso, Secs) :-
    atom(Iso),
    atom_codes(Iso, Cs),
    phrase(local_time(Y, Mo, D, H, Mi, S), Cs),
    date_time_stamp(date(Y, Mo, D, H, Mi, S, 0, -, -), Secs),
    % it names a real moment: 2026-02-30 does not come back the same
    stamp_date_time(Secs, date(Y, Mo, D, H, Mi, S1, _, _, _), 'UTC'),
    S1 =:= S.

% YYYY-MM-DDTHH:MM or YYYY-MM-DDTHH:MM:SS, local time (no zone)
local_time(Y, Mo, D, H, Mi, S) -->
    digits(4, Y), "-", digits(2, Mo), "-", digits(2, D), "T",
    digits(2, H), ":", digits(2, Mi),
    (   ":" -> digits(2, S) ; { S = 0 } ).

digits(N, V) -->
    { length(Ds, N) },
    Ds,
    { maplist([C]>>code_type(C, digit), Ds), number_codes(V, Ds) }.
