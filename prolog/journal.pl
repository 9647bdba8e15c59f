:- module(journal,
          [ journal_persistent/1,       % +PIs
            journal_open/2,             % +Directory, +Options
            journal_close/0,
            journal_directory/1,        % -Directory
            journal_read_only/0,
            journal_assert/1,           % +Module:Fact
            journal_retract/1,          % +Module:Fact
            journal_transaction/1,      % :Goal
            journal_suspended/1,        % :Goal
            journal_hypothetical/1,     % :Goal
            journal_compact/0,
            journal_run_begin/0,
            journal_run_end/0,
            journal_run_rollback/1,     % -Undone
            journal_reset/0,
            journal_generation/1,       % -Generation
            journal_watch/2,            % +Watch, +Sources
            journal_watch_touch/1,      % +Watch
            journal_watch_generation/2  % +Watch, -Generation
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(janus), [py_call/2, py_iter/3, py_add_lib_dir/1]).
:- use_module(legacy_journal, [legacy_memory/1, legacy_load/2, legacy_retire/1]).

/** <module> Facts that survive their process, in a memory's store

Persistent facts are dynamic predicates declared with journal_persistent/1.
They change only through journal_assert/1 and journal_retract/1, grouped by
journal_transaction/1 into transactions.  A transaction is one transaction
of the memory's store (`pyengine/store.py`: one SQLite file, `memory.db`,
in WAL mode with synchronous=FULL, every record checksummed), written
before the call that made it returns; when the write fails (a full disk, a
failed sync), the call raises and the transaction is undone in memory too.

On journal_open/2 the store's snapshot is loaded and its transactions
after the snapshot are replayed; a damaged store is refused with its file,
the damaged record and what to do, and nothing of it is loaded.  One
process writes to a memory (an exclusive lock on its directory, which
deleting no file defeats); readers (option read_only(true)) take no lock,
see the memory as of their open, and write nothing.  What is loaded at
open without the journal (journal_suspended/1: the ontology, the default
policies) is never written to the store.  A directory of the earlier
format (`journal.pl` and `snapshot.bin`, legacy_journal.pl) is converted
by its first writer.

```
?- journal_persistent([user:likes/2]),
   journal_open('/tmp/kb', []),
   journal_transaction(journal_assert(user:likes(mary, wine))).
```
*/

:- meta_predicate
    journal_transaction(0),
    journal_suspended(0),
    journal_hypothetical(0).

:- dynamic
    persistent_/2,                  % Module, Name/Arity
    watch_/2,                       % Source (Module:Name/Arity or watch(W)), Watch
    watch_key_/1,                   % Watch (also its global variable)
    state_/3,                       % Directory, Sync, Mode (write or read)
    size_/3,                        % Transactions, TransactionChars, SnapshotChars
    base_/2,                        % Hash, Module:Fact loaded at open, never written
    gone_/1,                        % Module:Fact loaded at open, since retracted
    run_/0.                         % a run is under way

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
%   Open the memory in Directory and load its facts on top of what the
%   persistent predicates already hold.  Options:
%
%     - sync(+How): `fsync` (default): every transaction survives a power
%       cut; `flush`: a killed process; `none`: leaves it to the system;
%     - read_only(+Bool): `true` opens to read: no lock, nothing created
%       or written (a transaction that changes a persistent fact raises a
%       permission error); default `false`, which creates Directory and
%       its store when missing.
%
%   @error permission_error(open, journal, Open) if a journal is open
%   already; permission_error(open, memory, Dir) if another process
%   writes to it; existence_error(memory, Dir) for a reader of a
%   directory without a memory; domain_error(intact_memory, Dir) if its
%   store is damaged.

journal_open(Dir0, Options) :-
    must_be(atom, Dir0),
    must_be(list, Options),
    option_sync(Options, Sync),
    option(read_only(ReadOnly), Options, false),
    must_be(boolean, ReadOnly),
    (   state_(Open, _, _)
    ->  permission_error(open, journal, Open)
    ;   true
    ),
    absolute_file_name(Dir0, Dir),
    (   ReadOnly == true
    ->  open_store(Dir, Sync, read),
        load_store(Dir)
    ;   legacy_memory(Dir)
    ->  convert_legacy(Dir, Sync)
    ;   open_store(Dir, Sync, write),
        load_store(Dir)
    ).

open_store(Dir, Sync, Mode) :-
    (   Mode == write -> Writer = true ; Writer = false ),
    store_call(Dir, open_store(Dir, @(Writer), Sync), [N, C, S]),
    assertz(state_(Dir, Sync, Mode)),
    retractall(size_(_, _, _)),
    assertz(size_(N, C, S)).

% The earlier format, loaded as it was and written as the store's snapshot
% (which replaces whatever a conversion cut short had written), then its
% files retired.
convert_legacy(Dir, Sync) :-
    catch(transaction(legacy_load(Dir, loaded_fact)), E, ( changed, throw(E) )),
    open_store(Dir, Sync, write),
    catch(compact_store(Dir), E, ( journal_close_store, throw(E) )),
    legacy_retire(Dir).

% loaded_fact(+Term): a fact(M:H) or gone(M:H) of a snapshot, or a
% retracted(M:H) of the earlier format's journal
loaded_fact(fact(M:H)) :- !,
    persistent_check(M:H),
    assertz(M:H).
loaded_fact(retracted(M:H)) :- !,            % the earlier format's journal
    persistent_check(M:H),
    (   retract(M:H) -> note_retracted(M:H) ; true ).
loaded_fact(gone(M:H)) :- !,                 % loaded at open, retracted since
    persistent_check(M:H),
    (   retract(M:H) -> true ; true ),
    term_hash(M:H, Hash),
    (   base_(Hash, F), F =@= M:H -> retract(base_(Hash, F)) ; true ),
    assertz(gone_(M:H)).
loaded_fact(T) :-
    domain_error(snapshot_term, T).

loaded_op(Op) :-
    changed,
    apply_op_(Op).

apply_op_(+(M:H)) :- !, persistent_check(M:H), assertz(M:H).
apply_op_(-(M:H)) :- !, persistent_check(M:H), ( retract(M:H) -> note_retracted(M:H) ; true ).
apply_op_(Op) :- domain_error(journal_operation, Op).

% All or nothing: a store refused part-way leaves no fact of it loaded,
% and is closed.
load_store(Dir) :-
    catch(transaction(forall(store_records(Dir, R), load_record(Dir, R))),
          E, ( journal_close_store, changed, throw(E) )).

store_records(Dir, R) :-
    packed_by(Prolog),
    catch(py_iter('pyengine.store':records(Dir, Prolog), R, [py_string_as(string)]), E,
          store_error(Dir, E)).

load_record(Dir, -("facts", Text)) :- !,
    setup_call_cleanup(open_string(Text, In),
                       load_facts(In, Dir),
                       close(In)).
load_record(Dir, -("packed", Packed)) :- !,
    catch(( fast_term_serialized(Terms, Packed), must_be(list, Terms) ),
          E, record_error(Dir, snapshot, E)),
    catch(maplist(loaded_fact, Terms), E, record_error(Dir, snapshot, E)).
load_record(Dir, -("tx", Seq, Text)) :- !,
    catch(( term_string(Ops, Text), must_be(list, Ops), maplist(loaded_op, Ops) ),
          E, record_error(Dir, transaction(Seq), E)).
load_record(Dir, -("error", Class, Msg)) :- !,
    store_formal(Class, Dir, Formal),
    throw(error(Formal, context(_, Msg))).
load_record(Dir, R) :-
    record_error(Dir, record, error(domain_error(store_record, R), _)).

load_facts(In, Dir) :-
    catch(read_term(In, T, []), E, record_error(Dir, snapshot, E)),
    (   T == end_of_file
    ->  true
    ;   catch(loaded_fact(T), E, record_error(Dir, snapshot, E)),
        load_facts(In, Dir)
    ).

% a record that passed its checksum but cannot be loaded: written by
% another program, or by a version with other persistent predicates
record_error(Dir, Where, error(Formal, _)) :-
    !,
    error_line(error(Formal, _), Line),
    format(string(Msg), "~w/memory.db: ~w: ~w; the memory cannot be opened by this version",
           [Dir, Where, Line]),
    throw(error(domain_error(intact_memory, Dir), context(_, Msg))).
record_error(_, _, E) :-
    throw(E).

error_line(E, Line) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(string(S), print_message_lines(current_output, '', Lines))
    ;   format(string(S), "~q", [E])
    ),
    split_string(S, "\n", " ", Parts),
    atomic_list_concat(Parts, ' ', Line).

option_sync(Options, Sync) :-
    (   memberchk(sync(Sync), Options)
    ->  (   memberchk(Sync, [fsync, flush, none])
        ->  true
        ;   must_be(atom, Sync),
            domain_error(oneof([fsync, flush, none]), Sync)
        )
    ;   Sync = fsync
    ).

%   The store is pyengine.store (Python's sqlite3), reached through janus.
%   In a plain swipl the Python package is found beside the Prolog files
%   (a source tree) or above them (an installed package).

store_call(Dir, Call, Result) :-
    ensure_store_module,
    catch(py_call('pyengine.store':Call, Result), E, store_error(Dir, E)).

:- dynamic store_module_found_/0.

ensure_store_module :-
    store_module_found_, !.
ensure_store_module :-
    (   catch(py_call(importlib:import_module('pyengine.store'), _), _, fail)
    ->  true
    ;   module_property(journal, file(File)),
        file_directory_name(File, PrologDir),          % .../prolog or .../pyengine/prolog
        file_directory_name(PrologDir, Up),
        file_directory_name(Up, UpUp),
        (   member(Root, [Up, UpUp]),
            directory_file_path(Root, 'pyengine/store.py', Py),
            exists_file(Py)
        ->  py_add_lib_dir(Root)
        ;   true
        ),
        py_call(importlib:import_module('pyengine.store'), _)
    ),
    assertz(store_module_found_).

%   A Python error of the store, as an ISO error with its one-line message.
store_error(Dir, error(python_error(Class, Value), _)) :-
    !,
    py_call(str(Value), Msg0),
    atom_string(Msg0, Msg),
    store_formal(Class, Dir, Formal),
    throw(error(Formal, context(_, Msg))).
store_error(_, E) :-
    throw(E).

store_formal(Class, Dir, Formal) :-
    string(Class), !,
    atom_string(A, Class),
    store_formal(A, Dir, Formal).
store_formal('StoreInUse', Dir, permission_error(open, memory, Dir)) :- !.
store_formal('NoStore', Dir, existence_error(memory, Dir)) :- !.
store_formal('StoreDamaged', Dir, domain_error(intact_memory, Dir)) :- !.
store_formal(_, Dir, resource_error(memory_store(Dir))).

%!  journal_close is det.
%
%   Close the open journal, if any (compacting it first when it holds
%   more than 1 MB of transactions).  The facts stay in memory.

journal_close :-
    (   state_(_, _, write), \+ run_, size_(_, TxChars, _), TxChars > 1 000 000
    ->  catch(journal_compact, E, print_message(warning, E))   % the next open is faster
    ;   true
    ),
    journal_close_store.

journal_close_store :-
    retractall(run_),
    (   retract(state_(Dir, _, _))
    ->  store_call(Dir, close_store(Dir), _)
    ;   true
    ).

%!  journal_run_begin is det.
%!  journal_run_end is det.
%!  journal_run_rollback(-Undone) is det.
%
%   A run is many transactions that stand or fall together (a scenario
%   replayed): after journal_run_begin/0, journal_run_end/0 keeps them,
%   journal_run_rollback/1 undoes the Undone transactions made since in
%   the store, and a process that ends in between has them undone at the
%   next open.  The facts in memory are not rolled back: open the memory
%   again after a rollback.  No compaction runs during a run.  Without an
%   open store (a knowledge base in memory only) these do nothing.
%
%   @error permission_error(begin, run, Dir) when a run is under way.

journal_run_begin :-
    (   state_(Dir, _, write)
    ->  (   run_
        ->  permission_error(begin, run, Dir)
        ;   store_call(Dir, begin_run(Dir), _),
            assertz(run_)
        )
    ;   true
    ).

journal_run_end :-
    (   retract(run_), state_(Dir, _, _)
    ->  store_call(Dir, end_run(Dir), _),
        maybe_compact
    ;   true
    ).

journal_run_rollback(Undone) :-
    (   retract(run_), state_(Dir, _, _)
    ->  store_call(Dir, rollback_run(Dir), Undone)
    ;   Undone = 0
    ).

%!  journal_directory(-Directory) is semidet.
%
%   True when a journal is open on Directory.

journal_directory(Dir) :-
    state_(Dir, _, _).

%!  journal_read_only is semidet.
%
%   True when the open journal was opened to read only.

journal_read_only :-
    state_(_, _, read).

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

% An operation is recorded for the store; with no store open (a knowledge
% base in memory only) there is nothing to write it to.
record(Op) :-
    (   suspended_
    ->  true
    ;   state_(_, _, _)
    ->  assertz(pending_(Op))
    ;   true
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

% The transaction's operations, written to the store inside the Prolog
% transaction: when the write fails, it raises and the transaction is undone.
commit_pending :-
    findall(Op, retract(pending_(Op)), Ops),
    (   Ops == []
    ->  true
    ;   state_(Dir, _, Mode)
    ->  (   Mode == read
        ->  throw(error(permission_error(modify, memory, Dir),
                        context(_, "the memory was opened to read only")))
        ;   true
        ),
        format(string(Text), "~k", [Ops]),
        store_call(Dir, append(Dir, Text), _),
        retract(size_(N0, C0, S)),
        N is N0 + 1,
        string_length(Text, L),
        C is C0 + L,
        assertz(size_(N, C, S))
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

%!  journal_hypothetical(:Goal) is semidet.
%
%   Run Goal once as if its changes were made, then undo them: Goal sees
%   its own changes to the database, nothing of them is written or kept
%   (snapshot/1), and the numbers of the generation and of every watch
%   are as they were before, as what they count is.  What a module
%   cached before Goal stays valid; what it cached during Goal is undone
%   with it.  Goal's bindings are kept.

journal_hypothetical(Goal) :-
    journal_generation(G0),
    findall(W-V, ( watch_key_(W), journal_watch_generation(W, V) ), Ws),
    setup_call_cleanup(true,
                       snapshot(journal_suspended(Goal)),
                       restore_generations(G0, Ws)).

restore_generations(G0, Ws) :-
    nb_setval(journal_generation, G0),
    forall(member(W-V, Ws), nb_setval(W, V)).

%!  journal_compact is det.
%
%   Write all persistent facts as the store's snapshot, which replaces the
%   transactions it covers: one transaction of the store, so that a kill
%   at any point leaves the memory as it was or compacted.  What was loaded
%   at open without the journal is not written (loaded_at_open/1), so
%   compacting again changes nothing but the store's size.
%
%   @error existence_error(journal, open) when no journal is open;
%   permission_error(modify, memory, Dir) when it was opened to read only.

journal_compact :-
    (   state_(Dir, _, Mode)
    ->  true
    ;   existence_error(journal, open)
    ),
    (   Mode == read
    ->  throw(error(permission_error(modify, memory, Dir),
                    context(_, "the memory was opened to read only")))
    ;   true
    ),
    compact_store(Dir).

compact_store(Dir) :-
    packed_by(Prolog),
    catch(( write_parts(Dir), store_call(Dir, compact(Dir, Prolog), _) ),
          E, ( catch(store_call(Dir, compact_abort(Dir), _), _, true), throw(E) )),
    store_call(Dir, sizes(Dir), [N, C, S]),
    retractall(size_(_, _, _)),
    assertz(size_(N, C, S)).

% The snapshot's text, in parts of about 1 MB, handed to the store.
write_parts(Dir) :-
    new_part(P0),
    findall(gone(F), gone_(F), Gone),
    foldl(add_term(Dir), Gone, P0, P1),
    findall(M:Name/Arity, persistent_(M, Name/Arity), PIs),
    foldl(add_facts(Dir), PIs, P1, P),
    flush_part(Dir, P).

add_facts(Dir, M:Name/Arity, P0, P) :-
    functor(H, Name, Arity),
    findall(fact(M:H), ( M:H, \+ loaded_at_open(M:H) ), Ts),
    foldl(add_term(Dir), Ts, P0, P).

% part(Lines, LinesTail, Terms, TermsTail, Characters)
new_part(part(Lines, Lines, Terms, Terms, 0)).

add_term(Dir, T, part(Start, Tail0, Terms, TTail0, N0), P) :-
    format(string(S), "~k.~n", [T]),
    string_length(S, L),
    Tail0 = [S|Tail],
    TTail0 = [T|TTail],
    N is N0 + L,
    (   N > 1 000 000
    ->  flush_part(Dir, part(Start, Tail, Terms, TTail, N)),
        new_part(P)
    ;   P = part(Start, Tail, Terms, TTail, N)
    ).

% Each part goes to the store as its text and packed: the same terms in
% the binary term format, which this SWI-Prolog reads four to five times
% faster
% (the store keeps it for the version that wrote it, packed_by/1).
flush_part(Dir, part(Start, [], Terms, [], N)) :-
    (   N =:= 0
    ->  true
    ;   atomic_list_concat(Start, Text),
        fast_term_serialized(Terms, Packed),
        store_call(Dir, compact_part(Dir, Text, Packed), _)
    ).

% packed_by(-Prolog): the SWI-Prolog whose binary term format a packed
% part is in (its version and architecture)
packed_by(Prolog) :-
    current_prolog_flag(version, Version),
    current_prolog_flag(arch, Arch),
    format(string(Prolog), "swipl ~w ~w", [Version, Arch]).

% What was loaded at open without the journal (journal_suspended/1: the
% ontology, the default policies) is made again at every open, so it is
% never written into a snapshot.
loaded_at_open(M:H) :-
    term_hash(M:H, Hash),
    base_(Hash, F), F =@= M:H, !.

% The store is compacted when its transactions hold more than half the
% snapshot's text (and at least 4 MB), and when it is closed holding more
% than 1 MB of them: opening reads little besides the snapshot, and
% compacting costs a few times what writing the transactions did.
maybe_compact :-
    (   state_(_, _, write),
        \+ run_,
        size_(_, C, S),
        C > max(4 000 000, S / 2)
    ->  journal_compact
    ;   true
    ).
