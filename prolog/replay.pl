:- module(replay,
          [ replay_open/2,              % +File, -Steps
            replay_read/2,              % +File, -Steps
            replay_background/0,
            replay_step/2,              % +Index, -Result
            replay_close/0,
            scenario_replay/2           % +File, -Results
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(scenario).
:- use_module(episodic).
:- use_module(recall, [recall_parts/6]).

/** <module> Replaying a scenario into the memory

replay_open/2 reads and checks the whole scenario first (scenario_read/2),
so a malformed file is refused before anything in the memory changes; then
it adds the background.  replay_step/2 feeds one step: a snapshot is
observed and, if it makes an event, recalled before its label is read; a
label names the event of its snapshot, on which the caller trains the
memory (memory_train/2,3).  The steps of the scenario being replayed are
the only state kept between steps; replay_close/0 drops them.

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
    replay_read(File, N),
    replay_background.

%!  replay_read(+File, -Steps) is det.
%!  replay_background is det.
%
%   replay_open/2 in two: read and check the scenario File (nothing
%   changes), then add its background, so that a caller can start a run
%   (journal_run_begin/0) between the two only for a file that passed.

replay_read(File, N) :-
    scenario_read(File, S),
    nb_setval(replay_scenario, S),
    nb_setval(replay_steps, S.steps),
    length(S.steps, N).

replay_background :-
    nb_getval(replay_scenario, S),
    memory_background(S).

%!  replay_close is det.
%
%   Forget the steps of the scenario being replayed.

replay_close :-
    nb_setval(replay_scenario, []),
    nb_setval(replay_steps, []).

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
    (   nth1(I, Steps, Step)
    ->  true
    ;   existence_error(replay_step, I)
    ),
    (   Step = snapshot(Line, T, _Secs, Region, Atoms)
    ->  memory_observe_recall(T, Region, Atoms, R),
        (   R = ev(E, C, K, Recall, Lines)
        ->  Result = snapshot(T, Line, event(E, C, K, Recall, Lines))
        ;   Result = snapshot(T, Line, none)
        )
    ;   Step = label(Line, T, Type),
        Result = label(T, Line, Type)
    ).

%!  scenario_replay(+File, -Results) is det.
%
%   Replay the whole scenario; Results has a term result(Time, Event,
%   Recalled, Label, Critical) per event.

scenario_replay(File, Results) :-
    setup_call_cleanup(
        replay_open(File, N),
        ( numlist(1, N, Is),
          foldl(step_result, Is, none-[], Last-Rs0) ),
        replay_close),
    close_pending(Last, Rs0, Rs),
    reverse(Rs, Results).

% The recall of the event waiting for its label travels in the fold.
step_result(I, Pending-Rs0, Pending1-Rs) :-
    replay_step(I, R),
    (   R = snapshot(T, _, event(E, C, _, Recall, _))
    ->  close_pending(Pending, Rs0, Rs),
        Pending1 = pending(T, E, Recall, C)
    ;   R = label(T, _, L), Pending = pending(T, E, Recall, C)
    ->  memory_train(E, L, Recall),
        recall_type(Recall, Type),
        Rs = [result(T, E, Type, L, C)|Rs0],
        Pending1 = none
    ;   Pending1 = Pending, Rs = Rs0
    ).

close_pending(none, Rs, Rs).
close_pending(pending(T, E, Recall, C), Rs, [result(T, E, Type, none, C)|Rs]) :-
    recall_type(Recall, Type).

recall_type(Recall, Type) :-
    recall_parts(Recall, _, Type, _, _, _).
