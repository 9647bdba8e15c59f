% Helpers of bench/recall.py: build a memory of synthetic events quickly and
% time recall.  Loaded by the bench with consult/1 (a fixed file).
:- module(recall_bench, [bench_build/2, bench_query_event/2, bench_recall/3, bench_scan/3]).
:- use_module(library(lists)).
:- use_module(library(random)).
:- use_module(library(apply)).
:- use_module(library(statistics)).

:- dynamic spec_/2.

% bench_build(+N, +Seed): N events in memory, one in ten a semantic type
% (generalised, with an induced policy), the others single episodes.
bench_build(N, Seed) :-
    set_random(seed(Seed)),
    journal:journal_suspended(recall_bench:build(N)).

build(N) :-
    retractall(spec_(_, _)),
    numlist(1, 60, Cs), forall(member(C, Cs), ( format(atom(Cl), 'class_~d', [C]),
        format(atom(O), 'obj_~d', [C]), world:assertz(object_(O, Cl)), episodic:object_frame(O, _) )),
    forall(between(1, N, I), make(I)).

make(I) :-
    random_between(1, 300, P1), random_between(1, 300, P2),
    random_between(1, 60, A1), random_between(1, 60, A2),
    assertz(spec_(I, spec(P1, P2, A1, A2))),
    event(spec(P1, P2, A1, A2), E),
    format(atom(T), 'type_~d', [I]),
    (   I mod 10 =:= 0
    ->  frames:frame_subclass(E, T, G),
        episodic:frame_intersection(G, E),
        episodic:induce_policy(G, E),
        assertz(episodic:type_(T, G, 5))
    ;   assertz(episodic:type_(T, E, 1))
    ),
    episodic:event_keys(E, Keys),
    forall(member(K, Keys), assertz(episodic:index_(K, T))).

event(spec(P1, P2, A1, A2), E) :-
    format(atom(N1), 'p_~d', [P1]), format(atom(N2), 'p_~d', [P2]),
    format(atom(O1), 'o_obj_~d', [A1]), format(atom(O2), 'o_obj_~d', [A2]),
    random_between(0, 23, H), random_between(1, 28, D),
    frames:frame_new(time, T, [year=2026, month=2, day=D, hour=H, weekday=monday, part_of_day=morning]),
    Pred1 = new(predicate, [name=N1, arity=1, arguments=[O1], negated=false]),
    Pred2 = new(predicate, [name=N2, arity=2, arguments=[O1, O2], negated=false]),
    Not1 = new(predicate, [name=N1, arity=1, arguments=[O1], negated=true]),
    frames:frame_new(action, A, [preconditions=[Not1], effects=[Pred1, Pred2]]),
    frames:frame_new(event, E, [action=A, start_time=T, end_time=T,
                                end_location=new(location, [room_name=kitchen])]).

% bench_query_event(+Seed, -E): a fresh observation of the kind of a
% randomly chosen stored event (same effects, another time).
bench_query_event(Seed, E) :-
    set_random(seed(Seed)),
    aggregate_all(count, spec_(_, _), N),
    random_between(1, N, I),
    spec_(I, Spec),
    journal:journal_suspended(recall_bench:event(Spec, E)).

% bench_recall(+E, -Seconds, -Candidates): time one two-phase recall.
bench_recall(E, Secs, NC) :-
    statistics(cputime, T0),
    episodic:memory_recall(E, recall(_, Cands, _, _)),
    statistics(cputime, T1),
    Secs is T1 - T0,
    length(Cands, NC).

% bench_scan(+E, -Seconds, -Types): a linear scan over every stored policy.
bench_scan(E, Secs, NT) :-
    statistics(cputime, T0),
    aggregate_all(count, episodic:type_(_, _, _), NT),
    forall(episodic:type_(_, G, _), ignore(episodic:frames_match(G, E, _, _))),
    statistics(cputime, T1),
    Secs is T1 - T0.
