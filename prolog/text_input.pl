:- module(text_input,
          [ text_input_read/2,          % +File, -LineTerms
            depth_at_most/2             % @Term, +Max
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).

/** <module> Reading a file of terms that a user wrote: checked whole, never run

Scenario files, ontology files and benchmark files are read with
read_term/3, never consulted, and refused whole on the first problem, with
an error whose context names the file and line (file(File, Line, -1, _)):

  - bytes that are no UTF-8 text: domain_error(utf8_text, byte(Hex)), before
    the reader would print warnings for them;
  - a block comment, quoted atom, string or back-quoted text that is never
    closed: syntax_error(unterminated_block_comment), ... at the line it
    starts on;
  - brackets nested deeper than 1,000: resource_error(term_depth(1000)),
    found before the reader sees them (nested deeper than the C stack
    allows, they would end the process: the reader recurses in C, and a
    Python host gives no C-stack check), and a term nested deeper than
    that through operators, found right after it is read;
  - a syntax error, as the reader reports it.
*/

%!  text_input_read(+File, -LineTerms) is det.
%
%   LineTerms is a Line-Term pair for each term of File, in order, once
%   the whole file passed the checks above.  Variables are allowed (a
%   pattern of a scenario's critical state has them).

text_input_read(File, Clauses) :-
    must_be(atom, File),
    setup_call_cleanup(open(File, read, Bytes, [type(binary)]),
                       read_stream_to_codes(Bytes, Octets),
                       close(Bytes)),
    utf8_text(Octets, File, Codes),
    lexically_bounded(Codes, File),
    string_codes(Text, Codes),
    setup_call_cleanup(open_string(Text, In),
                       ( set_stream(In, file_name(File)),
                         read_clauses(In, File, Clauses) ),
                       close(In)).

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

in_file(File, Line, Formal) :-
    throw(error(Formal, file(File, Line, -1, _))).

% utf8_text(+Octets, +File, -Codes): the octets decoded as UTF-8, or an
% error naming the line of the first byte that is none
utf8_text(Octets, File, Codes) :-
    (   max_list(Octets, Max), Max < 0x80
    ->  Codes = Octets                  % ASCII, the usual case
    ;   Octets == []
    ->  Codes = []
    ;   utf8_text(Octets, File, 1, Codes)
    ).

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
    (   plain(C)
    ->  scan(Cs, File, Line, D)
    ;   C =:= 0'\n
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

% a character that opens, closes or starts nothing: letters and most
% others (the ones that do are \n " % ' ( ) / 0 [ ] ` { })
plain(C) :- C >= 0'a, !, C =\= 0'{, C =\= 0'}.
plain(C) :- C >= 0'A, !, C =\= 0'[, C =\= 0'], C =\= 0'`.
plain(C) :- C >= 0'1, !.
plain(C) :- C >= 0'*, C =< 0'., !.
plain(C) :- C =:= 0' .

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

%!  depth_at_most(@Term, +Max) is semidet.
%
%   Term is nested at most Max deep, its leaves counted (f(a) is 2 deep):
%   a walk with a list of what is left, no recursion in C or in Prolog.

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

