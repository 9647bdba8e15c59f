:- module(legacy_journal,
          [ legacy_memory/1,            % +Directory
            legacy_load/2,              % +Directory, :OnFact
            legacy_retire/1             % +Directory
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(readutil)).

/** <module> Reading a memory of the earlier format, to convert it

Before the store of `pyengine/store.py`, a memory directory held
`snapshot.bin` (or `snapshot.pl`: fact(M:H), gone(M:H) and covers(Id, N)
terms, ending in `end`) and `journal.pl` (a header journal(Id) and one
tx(Operations) term a line).  journal.pl converts such a directory at its
first writer's open: legacy_load/2 reads it as the earlier version did (a
torn last line dropped, damage in the middle refused with its file and
line), the facts are written as the new store's snapshot, and
legacy_retire/1 renames the old files (`journal.pl.converted`, ...), which
are then no longer read.
*/

:- meta_predicate legacy_load(+, 1).

%!  legacy_memory(+Directory) is semidet.
%
%   True when Directory holds a memory of the earlier format that was not
%   converted yet (its files not yet retired).

legacy_memory(Dir) :-
    member(F, ['journal.pl', 'snapshot.bin', 'snapshot.pl']),
    directory_file_path(Dir, F, Path),
    exists_file(Path),
    !.

%!  legacy_load(+Directory, :OnFact) is det.
%
%   Call OnFact on every fact(M:H) and gone(M:H) of the snapshot, then on
%   fact(M:H) or retracted(M:H) for each operation of the journal after
%   it, in order.
%
%   @error domain_error(complete_snapshot, File) for a snapshot cut short;
%   a syntax error or domain_error(journal_term, T), with the file and
%   line, for a journal damaged before its last line.

legacy_load(Dir, OnFact) :-
    load_snapshot(Dir, OnFact, Covers),
    directory_file_path(Dir, 'journal.pl', Journal),
    replay_journal(Journal, OnFact, Covers).

%!  legacy_retire(+Directory) is det.
%
%   Rename the earlier format's files (and its lock file) to `*.converted`.

legacy_retire(Dir) :-
    forall(( member(F, ['journal.pl', 'snapshot.bin', 'snapshot.pl', lock]),
             directory_file_path(Dir, F, Path),
             exists_file(Path) ),
           ( atom_concat(Path, '.converted', New),
             rename_file(Path, New) )).

load_snapshot(Dir, OnFact, Covers) :-
    directory_file_path(Dir, 'snapshot.bin', Bin),
    directory_file_path(Dir, 'snapshot.pl', Text),
    (   exists_file(Bin)
    ->  setup_call_cleanup(open(Bin, read, In, [type(binary)]),
                           snapshot_terms(In, Bin, fast_read, OnFact, none, Covers),
                           close(In))
    ;   exists_file(Text)
    ->  setup_call_cleanup(open(Text, read, In, [encoding(utf8)]),
                           snapshot_terms(In, Text, read, OnFact, none, Covers),
                           close(In))
    ;   Covers = none
    ).

snapshot_term(fast_read, In, T) :-
    catch(fast_read(In, T), error(syntax_error(_), _), T = end_of_file).
snapshot_term(read, In, T) :-
    read_term(In, T, []).

snapshot_terms(In, File, How, OnFact, C0, C) :-
    snapshot_term(How, In, T),
    (   T == end
    ->  C = C0
    ;   T == end_of_file
    ->  (   How == read
        ->  C = C0
        ;   throw(error(domain_error(complete_snapshot, File),
                        context(_, "the snapshot is cut short or damaged: restore the memory from a copy")))
        )
    ;   T = covers(Id, N)
    ->  snapshot_terms(In, File, How, OnFact, covers(Id, N), C)
    ;   ( T = fact(_:_) ; T = gone(_:_) )
    ->  call(OnFact, T),
        snapshot_terms(In, File, How, OnFact, C0, C)
    ;   domain_error(snapshot_term, T)
    ).

replay_journal(File, OnFact, Covers) :-
    (   exists_file(File)
    ->  setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                           replay(In, File, OnFact, Covers, new, 0),
                           close(In))
    ;   true
    ).

replay(In, File, OnFact, Covers, Id0, N) :-
    stream_property(In, position(Pos)),
    catch(read_term(In, T, [term_position(Start)]), E, true),
    (   nonvar(E)
    ->  torn_or_corrupt(In, Pos, E)
    ;   T == end_of_file
    ->  true
    ;   T = journal(Id1)
    ->  replay(In, File, OnFact, Covers, Id1, N)
    ;   T = tx(Ops)
    ->  N1 is N + 1,
        (   Covers = covers(Id0, Covered), N1 =< Covered
        ->  true                        % already in the snapshot
        ;   maplist(replay_op(OnFact, File, Start), Ops)
        ),
        replay(In, File, OnFact, Covers, Id0, N1)
    ;   stream_position_data(line_count, Start, Line),       % the term's own line
        throw(error(domain_error(journal_term, T), file(File, Line, -1, _)))
    ).

replay_op(OnFact, _, _, Op) :-
    (   Op = +(F) ; Op = assert(F) ),
    !,
    call(OnFact, fact(F)).
replay_op(OnFact, _, _, Op) :-
    (   Op = -(F) ; Op = retract(F) ),
    !,
    call(OnFact, retracted(F)).
replay_op(_, File, Pos, Op) :-
    stream_position_data(line_count, Pos, Line),
    throw(error(domain_error(journal_operation, Op), file(File, Line, -1, _))).

%   A syntax error is a torn tail when no line ends after it (a write cut
%   short is always the last, unterminated line); otherwise the journal is
%   damaged.

torn_or_corrupt(In, Pos, E) :-
    set_stream_position(In, Pos),
    read_string(In, _, Rest),
    split_string(Rest, "", " \t\r\n", [Term]),
    (   ( Term == "" ; sub_string(Term, _, _, _, "\n") )
    ->  throw(E)
    ;   true
    ).
