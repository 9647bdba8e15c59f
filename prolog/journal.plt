:- use_module(library(plunit)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(journal).
:- use_module(library(janus), [py_call/2]).

:- dynamic jt_fact/2, jt_other/1.
:- journal_persistent([user:jt_fact/2, user:jt_other/1]).

% Every directory a test makes is removed when the suite ends.
:- dynamic made_dir/1.

new_dir(Dir) :-
    tmp_file(journal_test, Dir),
    make_directory(Dir),
    assertz(made_dir(Dir)).

remove_dirs :-
    catch(journal_reset, _, true),
    forall(retract(made_dir(D)),
           catch(delete_directory_and_contents(D), _, true)).

reopen(Dir) :-
    journal_reset,
    journal_open(Dir, [sync(flush)]).

facts(Fs) :-
    findall(A-B, user:jt_fact(A, B), Fs).

journal_file(Dir, File) :-
    directory_file_path(Dir, 'journal.pl', File).

append_text(File, Text) :-
    setup_call_cleanup(open(File, append, S), write(S, Text), close(S)).

:- begin_tests(journal, [cleanup(remove_dirs)]).

test(survives_reopen, [setup(journal_reset), Fs == [a-1, 'it''s'-'a:-b', 'X'-"str"]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact('it''s', 'a:-b')),
    journal_assert(user:jt_fact('X', "str")),
    reopen(D),
    facts(Fs).

test(retract_survives_reopen, [setup(journal_reset), Fs == [b-2]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact(b, 2)),
    journal_retract(user:jt_fact(a, _)),
    reopen(D),
    facts(Fs).

test(transaction_is_atomic_on_error, [setup(journal_reset), Fs == [a-1]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    catch(journal_transaction(( journal_assert(user:jt_fact(b, 2)),
                                throw(stop) )), stop, true),
    facts(Fs0), Fs0 == [a-1],
    reopen(D),
    facts(Fs).

test(transaction_undone_on_failure, [setup(journal_reset), Fs == []]) :-
    new_dir(D),
    journal_open(D, []),
    \+ journal_transaction(( journal_assert(user:jt_fact(b, 2)), fail )),
    reopen(D),
    facts(Fs).

% sql(+Dir, +Statement): change the store behind the journal's back, as
% damage would
sql(Dir, Statement) :-
    directory_file_path(Dir, 'memory.db', Db),
    py_call(sqlite3:connect(Db), C),
    py_call(C:execute(Statement), _),
    py_call(C:commit(), _),
    py_call(C:close(), _).

% A record whose text changed is refused (its checksum), never loaded.
test(damaged_transaction_refused, [setup(journal_reset), error(domain_error(intact_memory, _))]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact(b, 2)),
    journal_close,
    sql(D, "UPDATE tx SET ops = replace(ops, 'b', 'c') WHERE seq = 2"),
    reopen(D).

% A transaction lost from the middle is refused: the head names more.
test(missing_transaction_refused, [setup(journal_reset), error(domain_error(intact_memory, _))]) :-
    new_dir(D),
    journal_open(D, []),
    forall(between(1, 3, I), journal_assert(user:jt_fact(I, I))),
    journal_close,
    sql(D, "DELETE FROM tx WHERE seq = 2"),
    reopen(D).

% A refused memory leaves no fact of it loaded.
test(refused_loads_nothing, [setup(journal_reset), Fs == []]) :-
    new_dir(D),
    journal_open(D, []),
    forall(between(1, 3, I), journal_assert(user:jt_fact(I, I))),
    journal_close,
    sql(D, "DELETE FROM tx WHERE seq = 3"),
    journal_reset,
    catch(journal_open(D, []), error(domain_error(intact_memory, _), _), true),
    \+ journal_directory(_),
    facts(Fs).

test(compact_keeps_facts, [setup(journal_reset), Fs == [a-1, c-3]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact(b, 2)),
    journal_retract(user:jt_fact(b, 2)),
    journal_compact,
    journal_assert(user:jt_fact(c, 3)),
    reopen(D),
    facts(Fs).

% What is loaded at open without the journal (journal_suspended/1, as the
% ontology is) is never written into a snapshot: compacting again and
% again changes nothing, and reopening does not double it.
load_base :-
    journal_suspended(( journal_assert(user:jt_fact(base, 1)),
                        journal_assert(user:jt_fact(base, 2)) )).

reopen_with_base(Dir) :-
    journal_reset,
    load_base,
    journal_open(Dir, [sync(flush)]).

% the characters of the snapshot
snapshot_size(Dir, N) :-
    py_call('pyengine.store':sizes(Dir), [_, _, N]).

test(compaction_writes_nothing_loaded_at_open,
     [setup(journal_reset), Fs == [base-1, base-2, a-1]]) :-
    new_dir(D),
    load_base,
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_compact, snapshot_size(D, N1),
    reopen_with_base(D), journal_compact, snapshot_size(D, N2),
    reopen_with_base(D), journal_compact, snapshot_size(D, N3),
    N1 == N2, N2 == N3,
    reopen_with_base(D),
    facts(Fs).

% A fact loaded at open that a transaction retracts stays retracted after
% compaction and reopening.
test(retracted_base_fact_stays_retracted, [setup(journal_reset), Fs == [base-2]]) :-
    new_dir(D),
    load_base,
    journal_open(D, []),
    journal_retract(user:jt_fact(base, 1)),
    reopen_with_base(D),
    facts(Fs0), Fs0 == [base-2],
    journal_compact,
    reopen_with_base(D),
    facts(Fs).

% A damaged snapshot part is refused.
test(damaged_snapshot_refused, [setup(journal_reset), error(domain_error(intact_memory, _))]) :-
    new_dir(D),
    journal_open(D, []),
    forall(between(1, 50, I), journal_assert(user:jt_fact(I, I))),
    journal_compact,
    journal_close,
    sql(D, "UPDATE snapshot SET facts = replace(facts, '17', '18')"),
    reopen(D).

% The packed parts of a snapshot (the binary term format) give the facts
% its text gives: any term a fact holds, read back the same either way.
odd_terms([ "a string", 'Quoted atom', 'ünïcödé', [], '[]', {x, y}, -0.0, 0.1, 1.0e300,
            -7, 12345678901234567890123, f(_, _Y, g([1, 2|_])), 'a:b'(c), - (1), 1 - 2,
            "line\nbreak", '\\' ]).

test(packed_parts_give_the_facts_of_the_text, [setup(journal_reset)]) :-
    new_dir(D),
    journal_open(D, []),
    odd_terms(Ts),
    forall(nth1(I, Ts, T), journal_assert(user:jt_fact(I, T))),
    findall(I-T, user:jt_fact(I, T), Expected),
    journal_compact,
    reopen(D),
    findall(I-T, user:jt_fact(I, T), Packed),
    assertion(Packed =@= Expected),
    journal_reset,
    sql(D, "DROP TABLE packed"),
    journal_open(D, [read_only(true)]),
    findall(I-T, user:jt_fact(I, T), Text),
    assertion(Text =@= Expected).

% A reader writes nothing: a change is refused and the store is as it was.
test(reader_writes_nothing, [setup(journal_reset), Fs == [a-1]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_reset,
    journal_open(D, [read_only(true)]),
    assertion(journal_read_only),
    catch(journal_assert(user:jt_fact(b, 2)), error(permission_error(modify, memory, _), _), true),
    catch(journal_compact, error(permission_error(modify, memory, _), _), true),
    reopen(D),
    facts(Fs).

% A reader of a directory without a memory creates nothing in it.
test(reader_of_no_memory, [setup(journal_reset)]) :-
    new_dir(D),
    catch(journal_open(D, [read_only(true)]), error(existence_error(memory, _), _), true),
    directory_files(D, Files),
    assertion(subtract(Files, ['.', '..'], [])).

% A memory of the earlier format (snapshot.pl and journal.pl) is converted
% at its first writer's open: its torn last line dropped, its files
% retired, its facts in the store.
test(earlier_format_converted, [setup(journal_reset), Fs == [a-1, c-3]]) :-
    new_dir(D),
    directory_file_path(D, 'snapshot.pl', S),
    directory_file_path(D, 'journal.pl', J),
    write_text(S, "covers('x-1', 1).\nfact(user:jt_fact(a, 1)).\nfact(user:jt_fact(b, 2)).\nend.\n"),
    write_text(J, "journal('x-1').\ntx([+(user:jt_fact(b, 2))]).\njournal('y-2').\n\c
                   tx([-(user:jt_fact(b, 2)), +(user:jt_fact(c, 3))]).\ntx([+(user:jt_fact(z,"),
    journal_open(D, []),
    facts(Fs0), assertion(Fs0 == [a-1, c-3]),
    journal_close,
    directory_file_path(D, 'journal.pl.converted', Retired),
    assertion(exists_file(Retired)),
    assertion(\+ exists_file(J)),
    reopen(D),
    facts(Fs).

% Damage in the middle of the earlier format's journal is refused with
% its line, and nothing is converted.
test(earlier_format_damaged_refused, [setup(journal_reset), error(syntax_error(_))]) :-
    new_dir(D),
    directory_file_path(D, 'journal.pl', J),
    write_text(J, "journal('x-1').\ntx([+(user:jt_fact(z,\ntx([+(user:jt_fact(b,2))]).\n"),
    journal_open(D, []).

% The earlier format's damage names the line of the damaged term.
test(earlier_format_names_the_damaged_line,
     [setup(journal_reset), error(domain_error(journal_operation, oops(_)), file(_, 3, _, _))]) :-
    new_dir(D),
    directory_file_path(D, 'journal.pl', J),
    write_text(J, "journal('x-1').\ntx([+(user:jt_fact(a, 1))]).\ntx([oops(user:jt_fact(b, 2))]).\n\c
                   tx([+(user:jt_fact(c, 3))]).\n"),
    journal_open(D, []).

write_text(File, Text) :-
    setup_call_cleanup(open(File, write, Out), write(Out, Text), close(Out)).

test(non_persistent_refused, [setup(journal_reset), error(permission_error(modify, non_persistent_predicate, _))]) :-
    journal_assert(user:not_declared(1)).

test(second_open_refused, [setup(journal_reset), error(permission_error(open, journal, _))]) :-
    new_dir(D1), new_dir(D2),
    journal_open(D1, []),
    journal_open(D2, []).

test(bad_sync_option, [setup(journal_reset), error(domain_error(oneof(_), sometimes))]) :-
    new_dir(D),
    journal_open(D, [sync(sometimes)]).

test(watch_of_one_predicate, [setup(journal_reset)]) :-
    journal_watch(jt_watch, [user:jt_fact/2]),
    journal_watch_generation(jt_watch, W0),
    journal_assert(user:jt_other(x)),
    journal_watch_generation(jt_watch, W1),
    assertion(W1 == W0),
    journal_assert(user:jt_fact(a, 1)),
    journal_watch_generation(jt_watch, W2),
    assertion(W2 > W1),
    journal_reset,
    journal_watch_generation(jt_watch, W3),
    assertion(W3 > W2).

test(watch_of_a_watch, [setup(journal_reset)]) :-
    journal_watch(jt_inner, []),
    journal_watch(jt_outer, [watch(jt_inner)]),
    journal_watch_generation(jt_outer, A0),
    journal_watch_touch(jt_inner),
    journal_watch_generation(jt_outer, A1),
    assertion(A1 > A0),
    journal_watch_generation(jt_inner, B0),
    journal_watch_touch(jt_outer),              % the outer one does not touch the inner
    journal_watch_generation(jt_inner, B1),
    assertion(B1 == B0).

test(watch_of_unknown_watch, [error(existence_error(journal_watch, jt_nope))]) :-
    journal_watch(jt_other_watch, [watch(jt_nope)]).

test(watch_of_unknown_predicate, [error(existence_error(persistent_predicate, user:nope/0))]) :-
    journal_watch(jt_watch, [user:nope/0]).

:- end_tests(journal).
