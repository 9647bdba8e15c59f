:- module(pyterm,
          [ py_encode/2,                % +Term, -Py
            py_decode/2,                % +Py, -Term
            py_read/2,                  % +Text, -Py
            error_info/5,               % +Error, -Kind, -Formal, -Culprit, -Message
            py_frame/2,                 % +Frame, -Dict
            py_ask/2                    % +Question, -Answer
          ]).
:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(frames).
:- autoload(library(janus), [py_call/2]).

/** <module> Terms to and from Python

Janus converts atoms, numbers, strings, lists and dicts itself, but not
compound terms.  The engine's Python side exchanges them in one agreed form:
a compound `f(A1, ..., An)` is the dict `py{'$c': f, args: [A1, ..., An]}`,
which Python reads as pyengine.frames.Compound.  Python strings arrive as
Prolog strings and are read as atoms: the engine's data are symbols.
*/

%!  py_encode(+Term, -Py) is det.
%
%   Py is Term in the form Python reads (see the module documentation);
%   a dict becomes a Python dict of its encoded values.

py_encode(T, P) :-
    (   var(T)
    ->  P = '$VAR'
    ;   is_list(T)
    ->  maplist(py_encode, T, P)
    ;   atomic(T)
    ->  P = T
    ;   is_dict(T)
    ->  dict_pairs(T, _, Pairs),
        maplist([K-V, K-PV]>>py_encode(V, PV), Pairs, PPairs),
        dict_pairs(P, py, PPairs)
    ;   compound_name_arguments(T, Name, Args),
        maplist(py_encode, Args, PArgs),
        P = py{'$c': Name, args: PArgs}
    ).

%!  py_read(+Text, -Py) is det.
%
%   Py is the ground term written in Text (Prolog syntax, as a user types
%   one on a command line), encoded as py_encode/2 does.  Nothing in it is
%   run.
%
%   @error syntax_error(...) for text that is no term
%   @error instantiation_error for a term with variables

py_read(Text, Py) :-
    must_be(text, Text),
    term_string(T, Text, [syntax_errors(error)]),
    must_be(ground, T),
    py_encode(T, Py).

%!  py_decode(+Py, -Term) is det.
%
%   Term is the Prolog term for the Python data Py: strings become atoms,
%   `@(true)`/`@(false)` the atoms true/false, and compound dicts compounds.
%
%   @error type_error(engine_data, Py) for None or a dict of another form.

py_decode(P, T) :-
    (   var(P)
    ->  instantiation_error(P)
    ;   string(P)
    ->  atom_string(T, P)
    ;   is_list(P)
    ->  maplist(py_decode, P, T)
    ;   P == @(true)
    ->  T = true
    ;   P == @(false)
    ->  T = false
    ;   is_dict(P), get_dict('$c', P, Name0), get_dict(args, P, Args0)
    ->  py_decode(Name0, Name),
        must_be(atom, Name),
        maplist(py_decode, Args0, Args),
        compound_name_arguments(T, Name, Args)
    ;   atomic(P), P \== @(none), \+ P = @(_)
    ->  T = P
    ;   type_error(engine_data, P)
    ).

%!  error_info(+Error, -Kind, -Formal, -Culprit, -Message) is det.
%
%   Kind is the name of the ISO error (existence_error, type_error, ...) or
%   the functor of a non-ISO exception; Formal the first argument of an
%   existence, type or domain error when it is an atom (frame, slot, ...),
%   else ''; Culprit the offending term as text
%   (or '' when there is none); Message the message SWI-Prolog prints for
%   it, one line.

error_info(E, Kind, What, Culprit, Message) :-
    (   E = error(Formal, _), nonvar(Formal)
    ->  functor(Formal, Kind, _),
        culprit(Formal, C),
        (   compound(Formal), arg(1, Formal, W), atom(W), Kind \== permission_error
        ->  What = W
        ;   What = ''
        )
    ;   callable(E)
    ->  functor(E, Kind, _), C = '', What = ''
    ;   Kind = unknown, C = '', What = ''
    ),
    (   C == '' -> Culprit = '' ; format(string(Culprit), '~q', [C]) ),
    error_text(E, Message).

culprit(existence_error(_, C), C) :- !.
culprit(existence_error(_, C, _), C) :- !.
culprit(type_error(_, C), C) :- !.
culprit(domain_error(_, C), C) :- !.
culprit(permission_error(_, _, C), C) :- !.
culprit(_, '').

error_text(E, Message) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(string(S0), print_message_lines(current_output, '', Lines))
    ;   format(string(S0), '~q', [E])
    ),
    split_string(S0, "\n", " ", Parts),
    atomic_list_concat(Parts, ' ', S1),
    normalize_space(string(Message), S1).

%!  py_frame(+Frame, -Dict) is det.
%
%   Dict describes Frame for Python (see pyengine.frames.view): its name,
%   kind, parents, ancestors and slots, each slot with its values as data
%   and as text.

py_frame(Frame, py{name: Frame, kind: Kind, parents: Parents,
                   ancestors: Ancestors, slots: Slots}) :-
    frame_describe(Frame, frame(Frame, Kind, Parents, Slots0)),
    frame_ancestors(Frame, Ancestors),
    maplist(py_slot, Slots0, Slots).

py_slot(slot(Name, Multi, DeclaredIn, Facets, Values, Source),
        py{name: Name, multivalued: Multi, declared_in: DeclaredIn,
           facets: FacetTexts, values: PyValues, values_text: ValueTexts,
           source: SourceText}) :-
    exclude([F]>>(F = doc(_)), Facets, Shown),
    maplist([T, X]>>format(string(X), '~q', [T]), Shown, FacetTexts),
    maplist(py_encode, Values, PyValues),
    maplist([T, X]>>format(string(X), '~q', [T]), Values, ValueTexts),
    (   Source = inherited(From)
    ->  format(string(SourceText), 'inherited from ~w', [From])
    ;   format(string(SourceText), '~w', [Source])
    ).

%!  py_ask(+Question, -Answer) is det.
%
%   The question closure of train_manual/4 when a Python program trains:
%   the question goes to the callable given to pyengine.memory.Memory.train,
%   whose answer (yes or no) comes back as an atom.

py_ask(Q, A) :-
    py_encode(Q, PQ),
    py_call('pyengine.memory':'_ask'(PQ), A0),
    atom_string(A, A0).
