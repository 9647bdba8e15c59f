:- module(replay,
          [ replay_open/2,              % +File, -Steps
            replay_step/2,              % +Index, -Result
            replay_train/2,             % +Event, +Label
            remember_recall/2,          % +Event, +Recall
            scenario_replay/2           % +File, -Results
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(scenario).
:- use_module(episodic).

/** <module> Replaying a scenario into the memory

replay_open/2 reads and checks the whole scenario first (scenario_read/2),
so a malformed file is refused before anything in the memory changes; then
it adds the background.  replay_step/2 feeds one step: a snapshot is
observed and, if it makes an event, recalled before its label is read; a
label trains the memory on the event of its snapshot.

```
?- kb_open('memory/', []), memory_init,
   scenario_replay('friend_visits.pl', Results).
```
*/

%!  replay_open(+File, -Steps) is det.
%
%   Read the scenario File, add its background and get ready to replay its
%   Steps (the number of snapshots and labels).

replay_open(File, N) :-
    scenario_read(File, S),
    memory_background(S),
    nb_setval(replay_steps, S.steps),
    nb_setval(replay_recalls, []),
    length(S.steps, N).

%!  replay_step(+Index, -Result) is det.
%
%   Feed step Index (1-based).  Result is one of
%
%     - snapshot(Time, Line, none): no event;
%     - snapshot(Time, Line, event(E, Critical, Kind, Recall, Lines)): an
%       event, what was recalled for it (see memory_recall/2) and why
%       (memory_explain/2);
%     - label(Time, Line, Type): the label of the snapshot at Time.

replay_step(I, Result) :-
    nb_getval(replay_steps, Steps),
    nth1(I, Steps, Step),
    (   Step = snapshot(Line, T, Secs, Region, Atoms)
    ->  memory_observe(T, Secs, Region, Atoms, R),
        (   R = event(E, C, K)
        ->  memory_recall(E, Recall),
            remember_recall(E, Recall),
            memory_explain(Recall, Lines),
            Result = snapshot(T, Line, event(E, C, K, Recall, Lines))
        ;   Result = snapshot(T, Line, none)
        )
    ;   Step = label(Line, T, Type),
        Result = label(T, Line, Type)
    ).

%!  replay_train(+Event, +Label) is det.
%
%   Train the memory on Event with Label, given what was recalled for it.

replay_train(E, Label) :-
    (   nb_current(replay_recalls, Rs), memberchk(E-Recall, Rs)
    ->  true
    ;   memory_event(E, _, _, _, _)
    ->  memory_recall(E, Recall)
    ;   existence_error(event, E)
    ),
    memory_train(E, Label, Recall).

%!  remember_recall(+Event, +Recall) is det.
%
%   Keep what was recalled for Event, to train on its label later.

remember_recall(E, Recall) :-
    (   nb_current(replay_recalls, Rs0) -> true ; Rs0 = [] ),
    nb_setval(replay_recalls, [E-Recall|Rs0]).

%!  scenario_replay(+File, -Results) is det.
%
%   Replay the whole scenario; Results has a term result(Time, Event,
%   Recalled, Label, Critical) per event.

scenario_replay(File, Results) :-
    replay_open(File, N),
    numlist(1, N, Is),
    foldl(step_result, Is, none-[], Last-Rs0),
    close_pending(Last, Rs0, Rs),
    reverse(Rs, Results).

step_result(I, Pending-Rs0, Pending1-Rs) :-
    replay_step(I, R),
    (   R = snapshot(T, _, event(E, C, _, recall(Type, _, _, _), _))
    ->  close_pending(Pending, Rs0, Rs),
        Pending1 = pending(T, E, Type, C)
    ;   R = label(T, _, L), Pending = pending(T, E, Type, C)
    ->  replay_train(E, L),
        Rs = [result(T, E, Type, L, C)|Rs0],
        Pending1 = none
    ;   Pending1 = Pending, Rs = Rs0
    ).

close_pending(none, Rs, Rs).
close_pending(pending(T, E, Type, C), Rs, [result(T, E, Type, none, C)|Rs]).
