:- use_module(library(plunit)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(journal).

:- dynamic jt_fact/2, jt_other/1.
:- journal_persistent([user:jt_fact/2, user:jt_other/1]).

% Every directory a test makes is removed when the suite ends.
:- dynamic made_dir/1.

new_dir(Dir) :-
    tmp_file(journal_test, Dir),
    make_directory(Dir),
    assertz(made_dir(Dir)).

remove_dirs :-
    journal_reset,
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

test(torn_tail_opens_without_it, [setup(journal_reset), Fs == [a-1, b-2, c-3]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact(b, 2)),
    journal_close,
    journal_file(D, F),
    append_text(F, "tx([assert(user:jt_fact(z,"),
    reopen(D),
    facts(Fs0), Fs0 == [a-1, b-2],
    % the tear is cut off, so what is written next is read back
    journal_assert(user:jt_fact(c, 3)),
    reopen(D),
    facts(Fs).

test(torn_without_full_stop, [setup(journal_reset), Fs == [a-1]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_close,
    journal_file(D, F),
    append_text(F, "tx([assert(user:jt_fact(z,9))])"),
    reopen(D),
    facts(Fs).

test(corrupt_middle_refuses, [setup(journal_reset), error(syntax_error(_))]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_close,
    journal_file(D, F),
    append_text(F, "tx([assert(user:jt_fact(z,\ntx([assert(user:jt_fact(b,2))]).\n"),
    reopen(D).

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

% the number of terms in the snapshot
snapshot_lines(Dir, N) :-
    directory_file_path(Dir, 'snapshot.bin', F),
    setup_call_cleanup(open(F, read, In, [type(binary)]),
                       count_terms(In, 0, N),
                       close(In)).

count_terms(In, N0, N) :-
    fast_read(In, T),
    (   T == end -> N = N0 ; N1 is N0 + 1, count_terms(In, N1, N) ).

test(compaction_writes_nothing_loaded_at_open,
     [setup(journal_reset), Fs == [base-1, base-2, a-1]]) :-
    new_dir(D),
    load_base,
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_compact, snapshot_lines(D, N1),
    reopen_with_base(D), journal_compact, snapshot_lines(D, N2),
    reopen_with_base(D), journal_compact, snapshot_lines(D, N3),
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

% A snapshot cut short is refused, never opened as part of the memory.
test(truncated_snapshot_refused, [setup(journal_reset), error(domain_error(complete_snapshot, _))]) :-
    new_dir(D),
    journal_open(D, []),
    forall(between(1, 50, I), journal_assert(user:jt_fact(I, I))),
    journal_compact,
    journal_close,
    directory_file_path(D, 'snapshot.bin', F),
    size_file(F, Size),
    Half is Size // 2,
    setup_call_cleanup(open(F, update, S, [type(binary)]),
                       ( seek(S, Half, bof, _), set_end_of_stream(S) ),
                       close(S)),
    reopen(D).

% A crash after the snapshot was renamed into place but before the new
% journal replaced the old one: the old journal is replayed on top of a
% snapshot that holds it already.  Nothing may be applied twice.
test(compact_crash_applies_nothing_twice, [setup(journal_reset), Fs == [a-1, b-2]]) :-
    new_dir(D),
    journal_open(D, []),
    journal_assert(user:jt_fact(a, 1)),
    journal_assert(user:jt_fact(b, 2)),
    journal_file(D, F),
    read_file_to_string(F, Old, []),
    journal_compact,
    journal_close,
    setup_call_cleanup(open(F, write, S), write(S, Old), close(S)),
    reopen(D),
    facts(Fs).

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
