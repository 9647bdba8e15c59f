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
:- use_module(library(readutil)).

/** <module> Reading scenario files (../shared/scenarios/FORMAT.md)

A scenario is read term by term with read_term/3 and never consulted:
nothing in it is called.  The whole file is checked before anything is
returned; anything outside the format raises an error whose context names
the file and line:

  - bytes that are no UTF-8 text (domain_error(utf8_text, byte(B)));
  - a comment, quoted atom or string that is never closed
    (syntax_error(unterminated_comment), ...);
  - brackets nested deeper than 1,000 (resource_error(term_depth(1000))),
    found before the reader sees them (nested deeper than the C stack
    allows, they would end the process), and terms nested deeper than
    that through operators;
  - a syntax error;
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
    setup_call_cleanup(open(File, read, Bytes, [type(binary)]),
                       read_stream_to_codes(Bytes, Octets),
                       close(Bytes)),
    utf8_text(Octets, File, Codes),
    lexically_bounded(Codes, File),
    string_codes(Text, Codes),
    setup_call_cleanup(open_string(Text, In),
                       ( set_stream(In, file_name(File)),
                         read_clauses(In, File, Clauses) ),
                       close(In)),
    build(Clauses, File, Scenario).

read_clauses(In, File, Clauses) :-
    read_term(In, T, [term_position(Pos), variable_names(_)]),
    (   T == end_of_file
    ->  Clauses = []
    ;   stream_position_data(line_count, Pos, Line),
        (   depth_at_most(T, 1000)
        ->  true
        ;   in_file(File, Line, resource_error(term_depth(1000)))
        ),
        Clauses = [Line-T|Rest],
        read_clauses(In, File, Rest)
    ).

%   The text as a whole, before the reader sees it

% utf8_text(+Octets, +File, -Codes): the octets decoded as UTF-8, or an
% error naming the line of the first byte that is none
utf8_text(Octets, File, Codes) :-
    utf8_text(Octets, File, 1, Codes).

utf8_text([], _, _, []).
utf8_text([B|Bs], File, Line, [C|Cs]) :-
    (   B < 0x80
    ->  C = B, Rest = Bs
    ;   utf8_lead(B, N, C0),
        length(Conts, N),
        append(Conts, Rest0, Bs),
        foldl(utf8_cont, Conts, C0, C),
        utf8_shortest(N, C), C =< 0x10FFFF, \+ between(0xD800, 0xDFFF, C)
    ->  Rest = Rest0
    ;   format(atom(Hex), '0x~16r', [B]),
        in_file(File, Line, domain_error(utf8_text, byte(Hex)))
    ),
    (   C =:= 0'\n -> Line1 is Line + 1 ; Line1 = Line ),
    utf8_text(Rest, File, Line1, Cs).

utf8_lead(B, 1, C) :- B >= 0xC2, B =< 0xDF, !, C is B /\ 0x1F.
utf8_lead(B, 2, C) :- B >= 0xE0, B =< 0xEF, !, C is B /\ 0x0F.
utf8_lead(B, 3, C) :- B >= 0xF0, B =< 0xF4, C is B /\ 0x07.

utf8_cont(B, C0, C) :-
    B >= 0x80, B =< 0xBF,
    C is (C0 << 6) \/ (B /\ 0x3F).

utf8_shortest(1, C) :- C >= 0x80.
utf8_shortest(2, C) :- C >= 0x800.
utf8_shortest(3, C) :- C >= 0x10000.

% lexically_bounded(+Codes, +File): every comment, quoted atom, string and
% back-quoted text is closed, and brackets nest at most 1,000 deep
lexically_bounded(Codes, File) :-
    scan(Codes, File, 1, 0).

scan([], _, _, _).
scan([C|Cs], File, Line, D) :-
    (   C =:= 0'\n
    ->  Line1 is Line + 1, scan(Cs, File, Line1, D)
    ;   C =:= 0'%
    ->  skip_line(Cs, Rest),
        scan(Rest, File, Line, D)
    ;   C =:= 0'/, Cs = [0'*|Cs1]
    ->  block_comment(Cs1, File, Line, Line, Line1, Rest),
        scan(Rest, File, Line1, D)
    ;   C =:= 0'0, Cs = [0''|Cs1]
    ->  char_code_literal(Cs1, Rest),
        scan(Rest, File, Line, D)
    ;   memberchk(C, [0'', 0'", 0'`])
    ->  quoted(Cs, C, File, Line, Line, Line1, Rest),
        scan(Rest, File, Line1, D)
    ;   memberchk(C, [0'(, 0'[, 0'{])
    ->  D1 is D + 1,
        (   D1 > 1000
        ->  in_file(File, Line, resource_error(term_depth(1000)))
        ;   scan(Cs, File, Line, D1)
        )
    ;   memberchk(C, [0'), 0'], 0'}])
    ->  D1 is max(0, D - 1),         % too many closing: the reader says where
        scan(Cs, File, Line, D1)
    ;   scan(Cs, File, Line, D)
    ).

skip_line([], []).
skip_line([C|Cs], Rest) :-
    (   C =:= 0'\n -> Rest = [C|Cs] ; skip_line(Cs, Rest) ).

block_comment([], File, Start, _, _, _) :-
    in_file(File, Start, syntax_error(unterminated_block_comment)).
block_comment([C|Cs], File, Start, Line0, Line, Rest) :-
    (   C =:= 0'*, Cs = [0'/|Rest0]
    ->  Line = Line0, Rest = Rest0
    ;   C =:= 0'\n
    ->  Line1 is Line0 + 1,
        block_comment(Cs, File, Start, Line1, Line, Rest)
    ;   block_comment(Cs, File, Start, Line0, Line, Rest)
    ).

% 0'c, 0'\n, 0''' (and 0'' as SWI-Prolog reads it)
char_code_literal([0'\\, _|Rest], Rest) :- !.
char_code_literal([0'', 0''|Rest], Rest) :- !.
char_code_literal([_|Rest], Rest) :- !.
char_code_literal([], []).

quoted([], Q, File, Start, _, _, _) :-
    quote_name(Q, What),
    in_file(File, Start, syntax_error(What)).
quoted([C|Cs], Q, File, Start, Line0, Line, Rest) :-
    (   C =:= Q, Cs = [Q|Cs1]               % a doubled quote
    ->  quoted(Cs1, Q, File, Start, Line0, Line, Rest)
    ;   C =:= Q
    ->  Line = Line0, Rest = Cs
    ;   C =:= 0'\\, Cs = [E|Cs1]
    ->  ( E =:= 0'\n -> Line1 is Line0 + 1 ; Line1 = Line0 ),
        quoted(Cs1, Q, File, Start, Line1, Line, Rest)
    ;   C =:= 0'\n
    ->  Line1 is Line0 + 1,
        quoted(Cs, Q, File, Start, Line1, Line, Rest)
    ;   quoted(Cs, Q, File, Start, Line0, Line, Rest)
    ).

quote_name(0'', unterminated_quoted_atom).
quote_name(0'", unterminated_string).
quote_name(0'`, unterminated_back_quoted_text).

% depth_at_most(+Term, +Max): Term is nested at most Max deep (a walk
% with a list of what is left, no recursion in C or in Prolog)
depth_at_most(T, Max) :-
    depth_todo([T-1], Max).

depth_todo([], _).
depth_todo([T-D|Todo0], Max) :-
    D =< Max,
    (   compound(T)
    ->  compound_name_arguments(T, _, Args),
        D1 is D + 1,
        foldl(push(D1), Args, Todo0, Todo)
    ;   Todo = Todo0
    ),
    depth_todo(Todo, Max).

push(D, A, Todo, [A-D|Todo]).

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
