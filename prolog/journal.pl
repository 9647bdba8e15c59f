:- module(journal,
          [ journal_persistent/1,       % +PIs
            journal_open/2,             % +Directory, +Options
            journal_close/0,
            journal_directory/1,        % -Directory
            journal_assert/1,           % +Module:Fact
            journal_retract/1,          % +Module:Fact
            journal_transaction/1,      % :Goal
            journal_suspended/1,        % :Goal
            journal_compact/0,
            journal_reset/0,
            journal_generation/1,       % -Generation
            journal_watch/2,            % +Watch, +Sources
            journal_watch_touch/1,      % +Watch
            journal_watch_generation/2  % +Watch, -Generation
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- autoload(library(janus), [py_call/2]).

/** <module> A journal of facts that survives its process

Persistent facts are dynamic predicates declared with journal_persistent/1.
They change only through journal_assert/1 and journal_retract/1, grouped by
journal_transaction/1 into transactions.  A transaction is one line of the
journal, written and flushed (and by default fsync'ed) before the call that
made it returns, so a process killed after that keeps it.

A directory holds two files:

  - `snapshot.bin`: the facts as of the last journal_compact/0, in
    SWI-Prolog's fast binary term format (fast_write/2, read back about
    twice as fast as text), ending in the term `end`; written to a
    temporary file, synced and renamed into place (a `snapshot.pl` of
    earlier versions, the same terms as text, is still read);
  - `journal.pl`: a header term `journal(Id)` and one term
    `tx(Operations)` per committed transaction.

On journal_open/2 the snapshot is loaded and the journal replayed.  A journal
whose last line was torn (the process died in the middle of a write) opens
with every transaction before the tear; the torn tail is cut off.  A bad
term followed by further lines is corruption, not a tear: opening refuses
with a syntax error naming the file and line, and nothing is changed.

Unlike library(persistency), a torn tail does not prevent opening and each
transaction is synced before it returns.

```
?- journal_persistent([user:likes/2]),
   journal_open('/tmp/kb', []),
   journal_transaction(journal_assert(user:likes(mary, wine))).
```
*/

:- meta_predicate
    journal_transaction(0),
    journal_suspended(0).

:- dynamic
    persistent_/2,                  % Module, Name/Arity
    watch_/2,                       % Source (Module:Name/Arity or watch(W)), Watch
    watch_key_/1,                   % Watch (also its global variable)
    state_/4,                       % Directory, Stream, Sync, JournalId
    size_/3,                        % Transactions, JournalBytes0, SnapshotBytes
    base_/2,                        % Hash, Module:Fact loaded at open, never written
    gone_/1,                        % Module:Fact loaded at open, since retracted
    lock_/2.                        % Directory, FileDescriptor

:- thread_local
    pending_/1,                     % an operation of the transaction, in order
    suspended_/0.

%!  journal_persistent(+PIs:list) is det.
%
%   Declare the dynamic predicates (Module:Name/Arity) whose clauses are
%   facts kept by the journal.  Declaring one twice is harmless.

journal_persistent(PIs) :-
    must_be(list, PIs),
    maplist(declare_persistent, PIs).

declare_persistent(M:Name/Arity) :-
    !,
    must_be(atom, M), must_be(atom, Name), must_be(nonneg, Arity),
    (   persistent_(M, Name/Arity)
    ->  true
    ;   dynamic(M:Name/Arity),
        assertz(persistent_(M, Name/Arity))
    ).
declare_persistent(PI) :-
    type_error(qualified_predicate_indicator, PI).

%!  journal_open(+Directory, +Options) is det.
%
%   Open (creating if needed) the journal in Directory and load its facts
%   on top of what the persistent predicates already hold.  Options:
%
%     - sync(+How): `fsync` (default) flushes and fsyncs every transaction;
%       `flush` only flushes (survives a killed process, not a power cut);
%       `none` leaves it to the stream buffer.
%
%   Throws permission_error(open, journal, Dir) if a journal is open already.

journal_open(Dir0, Options) :-
    must_be(atom, Dir0),
    must_be(list, Options),
    option_sync(Options, Sync),
    (   state_(Open, _, _, _)
    ->  permission_error(open, journal, Open)
    ;   true
    ),
    absolute_file_name(Dir0, Dir),
    (   exists_directory(Dir) -> true ; make_directory_path(Dir) ),
    lock_directory(Dir),
    catch(open_locked(Dir, Sync), E, ( unlock_directory(Dir), throw(E) )).

open_locked(Dir, Sync) :-
    directory_file_path(Dir, 'snapshot.bin', Snapshot),
    directory_file_path(Dir, 'journal.pl', Journal),
    load_snapshot(Dir, Covers),
    replay_journal(Journal, Covers, Id, Count),
    file_bytes(Journal, JBytes),
    file_bytes(Snapshot, SBytes),
    open(Journal, append, Out, [encoding(utf8)]),
    assertz(state_(Dir, Out, Sync, Id)),
    retractall(size_(_, _, _)),
    assertz(size_(Count, JBytes, SBytes)),
    (   Id == new
    ->  new_journal_id(NewId),
        retract(state_(Dir, Out, Sync, _)),
        assertz(state_(Dir, Out, Sync, NewId)),
        write_line(Out, journal(NewId)),
        sync_stream(Out, Sync)
    ;   true
    ).

option_sync(Options, Sync) :-
    (   memberchk(sync(Sync), Options)
    ->  (   memberchk(Sync, [fsync, flush, none])
        ->  true
        ;   must_be(atom, Sync),
            domain_error(oneof([fsync, flush, none]), Sync)
        )
    ;   Sync = fsync
    ).

new_journal_id(Id) :-
    get_time(T),
    random_between(0, 1 000 000 000, R),
    format(atom(Id), '~0f-~d', [T*1000, R]).

%!  journal_close is det.
%
%   Close the open journal, if any.  The facts stay in memory.

journal_close :-
    (   journal_bytes(J, _, Written), J > 1 000 000, Written > 0   % a reader never writes
    ->  catch(journal_compact, E, print_message(warning, E))   % the next open is faster
    ;   true
    ),
    (   retract(state_(Dir, Out, Sync, _))
    ->  sync_stream(Out, Sync),
        close(Out),
        unlock_directory(Dir)
    ;   true
    ).

%   One process at a time may hold a journal: an exclusive flock(2) on the
%   file `lock` in the directory, which the kernel releases when the
%   process ends, however it ends.  Taken through Python's fcntl (janus is
%   a dependency; SWI-Prolog has no flock).

lock_directory(Dir) :-
    directory_file_path(Dir, lock, File),
    py_call(os:open(File, 66, 0o644), Fd),                  % O_RDWR | O_CREAT
    catch(py_call(fcntl:flock(Fd, 6)), _,                     % LOCK_EX | LOCK_NB
          ( py_call(os:close(Fd)),
            throw(error(permission_error(open, memory, Dir),
                        context(_, "it is in use by another process"))) )),
    assertz(lock_(Dir, Fd)).

unlock_directory(Dir) :-
    (   retract(lock_(Dir, Fd))
    ->  catch(py_call(os:close(Fd)), _, true)
    ;   true
    ).

%!  journal_directory(-Directory) is semidet.
%
%   True when a journal is open on Directory.

journal_directory(Dir) :-
    state_(Dir, _, _, _).

%!  journal_reset is det.
%
%   Close the journal and remove every clause of the persistent predicates.
%   Files on disk are not touched.

journal_reset :-
    changed,
    journal_close,
    retractall(base_(_, _)),
    retractall(gone_(_)),
    forall(persistent_(M, Name/Arity),
           ( functor(Head, Name, Arity), retractall(M:Head) )).

%!  journal_assert(+Fact) is det.
%
%   Add Fact (Module:Term) to its persistent predicate and record
%   the change in the current transaction.  Outside journal_transaction/1
%   the change is a transaction of its own.

journal_assert(Fact) :-
    checked_fact(Fact, M:T),
    in_transaction(( assertz(M:T), record(+(M:T)) )),
    (   suspended_ -> term_hash(M:T, H), assertz(base_(H, M:T)) ; true ),
    changed(M:T).

%!  journal_retract(+Fact) is semidet.
%
%   Remove the first clause that unifies with Fact and record it; fails if
%   there is none.

journal_retract(Fact) :-
    strip_fact(Fact, M:T),
    persistent_check(M:T),
    in_transaction(( retract(M:T), record(-(M:T)) )),
    note_retracted(M:T),
    changed(M:T).

% A fact loaded at open that a transaction retracts must stay retracted
% when the memory opens again from a snapshot: it is remembered as gone.
note_retracted(M:T) :-
    (   term_hash(M:T, H), base_(H, F), F =@= M:T
    ->  retract(base_(H, F)),
        (   suspended_ -> true ; assertz(gone_(M:T)) )
    ;   true
    ).

%!  journal_generation(-Generation) is det.
%
%   A number that changes whenever a persistent fact changes (in this
%   process): what is computed from the facts can be cached while it stays
%   the same.

journal_generation(G) :-
    (   nb_current(journal_generation, G0) -> G = G0 ; G = 0 ).

%!  journal_watch(+Watch, +Sources) is det.
%
%   Watch the Sources as one: journal_watch_generation/2 then changes
%   whenever a fact of any persistent predicate in Sources (Module:Name/Arity)
%   changes, or a watch in Sources (watch(Other)) changes, or every fact
%   may have (a reset, a replay).  One number to compare is cheaper than
%   one a predicate, for a cache checked at every call.  Watch is an atom
%   that also names the global variable (nb_setval/2) holding the number.
%
%   @error existence_error(persistent_predicate, PI) for a source that is
%   no persistent predicate, existence_error(journal_watch, W) for an
%   unknown watch.

journal_watch(W, Sources) :-
    must_be(atom, W),
    must_be(list, Sources),
    (   watch_key_(W)
    ->  true
    ;   assertz(watch_key_(W)),
        journal_generation(G),
        nb_setval(W, G)
    ),
    forall(member(Source, Sources), watch_source(Source, W)).

watch_source(watch(W0), W) :- !,
    (   watch_key_(W0)
    ->  ( watch_(watch(W0), W) -> true ; assertz(watch_(watch(W0), W)) )
    ;   existence_error(journal_watch, W0)
    ).
watch_source(M:Name/Arity, W) :-
    (   persistent_(M, Name/Arity)
    ->  ( watch_(M:Name/Arity, W) -> true ; assertz(watch_(M:Name/Arity, W)) )
    ;   existence_error(persistent_predicate, M:Name/Arity)
    ).

%!  journal_watch_touch(+Watch) is det.
%
%   Change the number of Watch and of every watch that includes it: for
%   a change the journal does not see (what a module computes from its
%   facts changed meaning).

journal_watch_touch(W) :-
    (   watch_key_(W)
    ->  next_generation(G),
        touch(W, G)
    ;   existence_error(journal_watch, W)
    ).

touch(W, G) :-
    nb_setval(W, G),
    forall(watch_(watch(W), W1), touch(W1, G)).

%!  journal_watch_generation(+Watch, -Generation) is det.
%
%   The number of Watch (journal_watch/2): it changes whenever what Watch
%   watches changes.

journal_watch_generation(W, G) :-
    (   nb_current(W, G0)
    ->  G = G0
    ;   watch_key_(W)
    ->  G = 0
    ;   existence_error(journal_watch, W)
    ).

% changed: any persistent fact may have changed (a reset, a replay).
changed :-
    next_generation(G),
    forall(watch_key_(W), nb_setval(W, G)).

% changed(+Module:Head): a fact of Head's predicate changed.
changed(M:H) :-
    next_generation(G),
    functor(H, Name, Arity),
    forall(watch_(M:Name/Arity, W), touch(W, G)).

next_generation(G) :-
    journal_generation(G0),
    G is G0 + 1,
    nb_setval(journal_generation, G).

in_transaction(Goal) :-
    (   nb_current(journal_depth, D), D > 0
    ->  once(Goal)
    ;   journal_transaction(Goal)
    ).

checked_fact(Fact, M:T) :-
    strip_fact(Fact, M:T),
    (   acyclic_term(T) -> true ; type_error(acyclic_term, T) ),
    persistent_check(M:T).

strip_fact(Fact, M:T) :-
    strip_module(Fact, M, T),
    must_be(callable, T).

persistent_check(M:T) :-
    functor(T, Name, Arity),
    (   persistent_(M, Name/Arity)
    ->  true
    ;   permission_error(modify, non_persistent_predicate, M:Name/Arity)
    ).

record(Op) :-
    (   suspended_
    ->  true
    ;   assertz(pending_(Op))
    ).

%!  journal_transaction(:Goal) is semidet.
%
%   Run Goal once as one transaction: its changes to persistent predicates
%   are visible to Goal, written to the journal as one line when Goal
%   succeeds, and undone when Goal fails or throws.  Nested transactions
%   join the outermost one.

journal_transaction(Goal) :-
    (   nb_current(journal_depth, D0) -> true ; D0 = 0 ),
    D is D0 + 1,
    setup_call_cleanup(
        b_setval_depth(D),
        (   D0 > 0
        ->  once(Goal)
        ;   retractall(pending_(_)),
            transaction(( once(Goal), commit_pending ))
        ),
        nb_setval(journal_depth, D0)),
    (   D0 =:= 0 -> maybe_compact ; true ).

b_setval_depth(D) :-
    nb_setval(journal_depth, D).

commit_pending :-
    findall(Op, retract(pending_(Op)), Ops),
    (   Ops \== []
    ->  (   state_(_, Out, Sync, _)
        ->  write_line(Out, tx(Ops)),
            sync_stream(Out, Sync),
            retract(size_(N0, J, S)),
            N is N0 + 1,
            assertz(size_(N, J, S))
        ;   true
        )
    ;   true
    ).

%!  journal_suspended(:Goal) is semidet.
%
%   Run Goal once with journaling off: its changes are made in memory only.
%   Used for facts that are loaded afresh at every start, such as the
%   ontology.

journal_suspended(Goal) :-
    (   suspended_
    ->  once(Goal)
    ;   setup_call_cleanup(assertz(suspended_),
                           once(Goal),
                           retractall(suspended_))
    ).

write_line(Out, Term) :-
    with_output_to(string(S),
                   write_term(Term, [ quoted(true), fullstop(true), nl(true) ])),
    write(Out, S).

sync_stream(Out, Sync) :-
    (   Sync == none
    ->  true
    ;   flush_output(Out),
        (   Sync == fsync
        ->  fsync(Out)
        ;   true
        )
    ).

% SWI-Prolog has no fsync/1.  Janus is a dependency of this project and
% shares the interpreter of the Python process that hosts Prolog, so
% os.fsync/1 does the job at a cost of a few microseconds.
fsync(Out) :-
    stream_property(Out, file_no(Fd)),
    catch(py_call(os:fsync(Fd)), E,
          ( print_message(warning, E), fail )),
    !.
fsync(_).

%!  journal_compact is det.
%
%   Write all persistent facts to a new snapshot and start an empty
%   journal.  The snapshot is written to a temporary file, synced and
%   renamed; it records which journal it covers, so a crash between the
%   rename and the new journal never applies a transaction twice.

journal_compact :-
    (   state_(Dir, Out, Sync, Id)
    ->  true
    ;   existence_error(journal, open)
    ),
    directory_file_path(Dir, 'snapshot.bin', Snapshot),
    directory_file_path(Dir, 'journal.pl', Journal),
    size_(Count, _, _),
    atom_concat(Snapshot, '.tmp', Tmp),
    setup_call_cleanup(
        open(Tmp, write, S, [type(binary)]),
        ( fast_write(S, covers(Id, Count)),
          forall(gone_(F), fast_write(S, gone(F))),
          forall(( persistent_(M, Name/Arity),
                   functor(H, Name, Arity),
                   M:H,
                   \+ loaded_at_open(M:H) ),
                 fast_write(S, fact(M:H))),
          fast_write(S, end),
          sync_stream(S, fsync)
        ),
        close(S)),
    rename_file(Tmp, Snapshot),
    directory_file_path(Dir, 'snapshot.pl', Old),
    (   exists_file(Old) -> delete_file(Old) ; true ),
    close(Out),
    new_journal_id(NewId),
    atom_concat(Journal, '.tmp', JTmp),
    setup_call_cleanup(open(JTmp, write, J, [encoding(utf8)]),
                       ( write_line(J, journal(NewId)), sync_stream(J, fsync) ),
                       close(J)),
    rename_file(JTmp, Journal),
    open(Journal, append, Out2, [encoding(utf8)]),
    retract(state_(Dir, Out, Sync, Id)),
    assertz(state_(Dir, Out2, Sync, NewId)),
    file_bytes(Journal, JBytes),
    file_bytes(Snapshot, SBytes),
    retractall(size_(_, _, _)),
    assertz(size_(0, JBytes, SBytes)).

file_bytes(File, Bytes) :-
    (   exists_file(File) -> size_file(File, Bytes) ; Bytes = 0 ).

% What was loaded at open without the journal (journal_suspended/1: the
% ontology, the default policies) is made again at every open, so it is
% never written into a snapshot.
loaded_at_open(M:H) :-
    term_hash(M:H, Hash),
    base_(Hash, F), F =@= M:H, !.

% A journal is compacted when it holds more than half the snapshot (and
% at least 4 MB), and when it is closed holding more than 1 MB: the memory
% on disk stays within about one and a half times what it holds, opening
% reads little text, and compacting costs a few times what journaling does.
maybe_compact :-
    (   journal_bytes(J, S, _),
        J > max(4 000 000, S / 2)
    ->  journal_compact
    ;   true
    ).

% journal_bytes(-Journal, -Snapshot, -Written): the bytes of the journal
% and the snapshot, and those this process wrote to the journal.
journal_bytes(J, S, Written) :-
    state_(_, Out, _, _),
    size_(_, J0, S),
    stream_property(Out, position(Pos)),
    stream_position_data(byte_count, Pos, Written),
    J is J0 + Written.

%   Loading

load_snapshot(Dir, Covers) :-
    directory_file_path(Dir, 'snapshot.bin', Bin),
    directory_file_path(Dir, 'snapshot.pl', Text),
    (   exists_file(Bin)
    ->  setup_call_cleanup(open(Bin, read, In, [type(binary)]),
                           load_snapshot_terms(In, Bin, fast_read, none, Covers),
                           close(In))
    ;   exists_file(Text)
    ->  setup_call_cleanup(open(Text, read, In, [encoding(utf8)]),
                           load_snapshot_terms(In, Text, read, none, Covers),
                           close(In))
    ;   Covers = none
    ).

snapshot_term(fast_read, In, T) :-
    catch(fast_read(In, T), error(syntax_error(_), _), T = end_of_file).
snapshot_term(read, In, T) :-
    read_term(In, T, []).

load_snapshot_terms(In, File, How, C0, C) :-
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
    ->  load_snapshot_terms(In, File, How, covers(Id, N), C)
    ;   T = fact(M:H)
    ->  persistent_check(M:H),
        assertz(M:H),
        load_snapshot_terms(In, File, How, C0, C)
    ;   T = gone(M:H)                   % loaded at open, retracted since
    ->  persistent_check(M:H),
        (   retract(M:H) -> true ; true ),
        term_hash(M:H, Hash),
        (   base_(Hash, F), F =@= M:H -> retract(base_(Hash, F)) ; true ),
        assertz(gone_(M:H)),
        load_snapshot_terms(In, File, How, C0, C)
    ;   domain_error(snapshot_term, T)
    ).

%   replay_journal(+File, +Covers, -Id)
%   Id is `new` when there is no journal (or only a torn header).

replay_journal(File, Covers, Id, Count) :-
    (   exists_file(File)
    ->  setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                           replay(In, File, Covers, new, Id, 0, Count, Tear),
                           close(In)),
        (   Tear == none
        ->  true
        ;   cut_tail(File, Tear)
        )
    ;   Id = new, Count = 0
    ).

replay(In, File, Covers, Id0, Id, N, Count, Tear) :-
    stream_property(In, position(Pos)),
    catch(read_term(In, T, []), E, true),
    (   nonvar(E)
    ->  torn_or_corrupt(In, File, Pos, E, Tear),
        Id = Id0, Count = N
    ;   T == end_of_file
    ->  Id = Id0, Count = N, Tear = none
    ;   T = journal(Id1)
    ->  replay(In, File, Covers, Id1, Id, N, Count, Tear)
    ;   T = tx(Ops)
    ->  N1 is N + 1,
        (   Covers = covers(Id0, Covered), N1 =< Covered
        ->  true                        % already in the snapshot
        ;   maplist(apply_op, Ops)
        ),
        replay(In, File, Covers, Id0, Id, N1, Count, Tear)
    ;   stream_position_data(line_count, Pos, Line),
        throw(error(domain_error(journal_term, T),
                    file(File, Line, -1, _)))
    ).

apply_op(Op) :-
    changed,
    apply_op_(Op).

apply_op_(+(M:H)) :- !, persistent_check(M:H), assertz(M:H).
apply_op_(-(M:H)) :- !, persistent_check(M:H), ( retract(M:H) -> note_retracted(M:H) ; true ).
apply_op_(assert(M:H)) :- !, persistent_check(M:H), assertz(M:H).      % before 2026-12
apply_op_(retract(M:H)) :- !, persistent_check(M:H), ( retract(M:H) -> note_retracted(M:H) ; true ).
apply_op_(Op) :- domain_error(journal_operation, Op).

%   A syntax error is a torn tail when no line ends after it: every line of
%   the journal is one complete term, so a write cut short is always the
%   last, unterminated line.  Otherwise the journal is corrupt.  Tear is the
%   byte offset to cut at: after the layout that ends the last good line.

torn_or_corrupt(In, File, Pos, E, Tear) :-
    set_stream_position(In, Pos),
    read_string(In, _, Rest),
    layout_prefix(Rest, Layout),
    sub_string(Rest, Layout, _, 0, Term),
    (   ( Term == "" ; sub_string(Term, _, _, _, "\n") )
    ->  throw(E)
    ;   stream_position_data(byte_count, Pos, Start),
        Tear is Start + Layout,
        stream_position_data(line_count, Pos, Line0),
        sub_string(Rest, 0, Layout, _, LayoutText),
        split_string(LayoutText, "\n", "", Parts),
        length(Parts, NL),
        Line is Line0 + NL - 1,
        print_message(warning, journal_torn_tail(File, Line))
    ).

layout_prefix(S, N) :-
    string_codes(S, Cs),
    layout_count(Cs, 0, N).

layout_count([C|Cs], N0, N) :-
    code_type(C, space),
    !,
    N1 is N0 + 1,
    layout_count(Cs, N1, N).
layout_count(_, N, N).

cut_tail(File, Offset) :-
    setup_call_cleanup(open(File, update, S, [type(binary)]),
                       ( seek(S, Offset, bof, _), set_end_of_stream(S) ),
                       close(S)).

:- multifile prolog:message//1.

prolog:message(journal_torn_tail(File, Line)) -->
    [ '~w:~w: the last transaction was cut short by a crash; \c
       it is dropped and the journal opens without it'-[File, Line] ].
