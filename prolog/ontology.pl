:- module(ontology,
          [ ontology_load/1,            % +File
            ontology_read_terms/3,      % +File, :Known, -Terms
            ontology_core_file/1,       % -File
            allen_relation/3,           % +Interval1, +Interval2, -Relation
            allen_relations/1           % -Relations
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(frames).
:- use_module(journal).
:- use_module(text_input, [text_input_read/2]).

:- meta_predicate ontology_read_terms(+, 1, -).

/** <module> Ontology files: generic frames as Prolog terms

An ontology file holds terms of two kinds, one per clause:

```
generic(Name, Parents, SlotSpecs).        % see frame_define/3
instance(Name, Generic, SlotValues).      % see frame_new/3
```

and may load the Prolog code of slot procedures with
`:- use_module(File).` (File relative to the ontology file), which is
loaded into module `user`, where unqualified slot procedures are called.  Anything else
is an error naming the file and line, and a file with any error adds
nothing.  The frames of an ontology are loaded afresh at every start and
are not written to the journal.

The core ontology (ontology/core.pl) holds the generic frames of section
4.2.3 of the thesis: event, action, predicate, object, time, location,
connected_event and temporal_relation.
*/

:- multifile user:file_search_path/2.
:- dynamic user:file_search_path/2.

%!  ontology_core_file(-File) is det.
%
%   File is the core ontology shipped with the engine.

ontology_core_file(File) :-
    module_property(ontology, file(Here)),
    file_directory_name(Here, PrologDir),
    file_directory_name(PrologDir, Top),
    directory_file_path(Top, 'ontology/core.pl', File0),
    (   exists_file(File0)
    ->  File = File0
    ;   existence_error(file, File0)
    ).

%!  ontology_load(+File) is det.
%
%   Load the frames of the ontology File.  All or nothing: a syntax error,
%   an unknown term or a frame that cannot be made raises an error with
%   the file and line, and no frame of File is added.

ontology_load(File) :-
    ontology_read_terms(File, known_term, Terms),
    absolute_file_name(File, Abs, [access(read)]),
    journal_suspended(transaction(maplist(load_term(Abs), Terms))).

%!  ontology_read_terms(+File, :Known, -Terms) is det.
%
%   Read the terms of File (text_input_read/2: checked whole, never
%   consulted) as Line-Term pairs, each checked with call(Known, Term).  A
%   syntax error, a variable or a term Known refuses raises an error
%   naming the file and the line (domain_error(ontology_term, Term) for a
%   refused one).

ontology_read_terms(File0, Known, Terms) :-
    must_be(atom, File0),
    absolute_file_name(File0, File, [access(read), file_errors(error)]),
    text_input_read(File, Terms),
    forall(member(Line-T, Terms), check_term(Known, T, File, Line)).

check_term(Known, T, File, Line) :-
    (   var(T)
    ->  in_file(File, Line, instantiation_error(T))
    ;   call(Known, T)
    ->  true
    ;   in_file(File, Line, domain_error(ontology_term, T))
    ).

known_term(generic(_, _, _)).
known_term(instance(_, _, _)).
known_term((:- use_module(_))).

load_term(File, Line-T) :-
    catch(load_term(T, File), error(E, _), in_file(File, Line, E)).

load_term(generic(Name, Parents, Slots), _) :-
    frame_define(Name, Parents, user:Slots).
load_term(instance(Name, Generic, Values), _) :-
    frame_new(Generic, Name, Values).
load_term((:- use_module(Spec)), File) :-
    file_directory_name(File, Dir),
    (   atom(Spec), \+ is_absolute_file_name(Spec)
    ->  directory_file_path(Dir, Spec, Path)
    ;   Path = Spec
    ),
    use_module(user:Path).

in_file(File, Line, Formal) :-
    throw(error(Formal, file(File, Line, -1, _))).

		 /*******************************
		 *      ALLEN'S RELATIONS       *
		 *******************************/

%!  allen_relations(-Relations) is det.
%
%   The 13 relations of Allen's interval algebra, with the names of the
%   thesis (section 4.2.3).

allen_relations([ precedes, meets, overlaps, finished_by, contains, starts,
                  equals, started_by, during, finishes, overlapped_by,
                  met_by, preceded_by ]).

%!  allen_relation(+Interval1, +Interval2, -Relation) is det.
%
%   Relation holds between Interval1 and Interval2, each interval(Start,
%   End) with numbers Start =< End: exactly one of the 13 relations does.

allen_relation(interval(S1, E1), interval(S2, E2), R) :-
    !,
    maplist([X]>>must_be(number, X), [S1, E1, S2, E2]),
    (   S1 =< E1, S2 =< E2
    ->  true
    ;   domain_error(interval, [interval(S1,E1), interval(S2,E2)])
    ),
    compare(CS, S1, S2),
    compare(CE, E1, E2),
    allen_(CS, CE, S1, E1, S2, E2, R).
allen_relation(I1, I2, _) :-
    type_error(interval, I1-I2).

allen_(<, _, _, E1, S2, _, precedes) :- E1 < S2, !.
allen_(<, _, _, E1, S2, _, meets) :- E1 =:= S2, !.
allen_(<, <, _, _, _, _, overlaps) :- !.
allen_(<, =, _, _, _, _, finished_by) :- !.
allen_(<, >, _, _, _, _, contains) :- !.
allen_(=, <, _, _, _, _, starts) :- !.
allen_(=, =, _, _, _, _, equals) :- !.
allen_(=, >, _, _, _, _, started_by) :- !.
allen_(>, _, S1, _, _, E2, preceded_by) :- S1 > E2, !.
allen_(>, _, S1, _, _, E2, met_by) :- S1 =:= E2, !.
allen_(>, <, _, _, _, _, during) :- !.
allen_(>, =, _, _, _, _, finishes) :- !.
allen_(>, >, _, _, _, _, overlapped_by).
