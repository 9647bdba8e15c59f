:- module(episodic,
          [ memory_init/0,
            memory_observe_recall/4,    % +Iso, +Region, +Atoms, -Result
            memory_train/2,             % +Event, +Label
            memory_train/3,             % +Event, +Label, +Recall
            memory_types/1,             % -Types
            memory_type/3,              % ?Type, ?Generic, ?Count
            memory_rules/2,             % +Type, -Lines
            frame_rules/3,              % +Generic, +Title, -Lines
            generic_frames/2,           % +Generic, -Frames
            memory_label/2,             % ?Event, ?Label
            memory_recalled/2,          % ?Event, ?Type
            memory_episode_type/2,      % ?Event, ?Type
            memory_typed_on/3,          % ?Type, ?Day, ?Event
            memory_types_reindex/0,
            memory_types_index_reset/0,
            memory_forget_type/1,       % +Type
            memory_forget_about/2,      % +Object, -Count
            memory_forget_before/2      % +Iso, -Count
          ]).
:- reexport(events, [ memory_background/1, memory_observe/5, memory_event/5,
                      event_intermediate/2, event_objects/2 ]).
:- reexport(matching, [ frames_match/4, policy_of/2 ]).
:- reexport(recall, [ memory_recall/2 ]).
:- reexport(induction, [ frame_intersection/2, induce_policy/2 ]).
:- reexport(explain, [ memory_explain/2 ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(journal).
:- use_module(frames).
:- use_module(rdr).
:- use_module(scenario, [time_stamp/2]).
:- use_module(events).
:- use_module(matching).
:- use_module(recall).
:- use_module(induction).
:- use_module(explain).

/** <module> Episodic memory: the engine's API

The stages live in their own modules: events.pl (observations to events,
algorithms 15 to 20), matching.pl (frame matching, 29 to 36), recall.pl
(event types and two-phase recall, 27), induction.pl (intersection,
induction and exceptions, 40 to 47) and explain.pl (explanations).  This
module puts them together: training from a label, the learned rules as
clauses, and forgetting.

Training from a label (memory_train/3): every type that matched the event
wrongly is specialised (an exception under the rule that fired); then the
label's type is made from the event by createFrameSubclass (algorithm 14)
or generalised with it by frame intersection and induction.

```
?- kb_open('memory/', []),
   memory_observe_recall('2026-03-02T08:40:00', hallway, [at_house(jack)], R),
   R = ev(E, _, _, Recall, Why), memory_train(E, jack_visits, Recall).
```
*/

:- dynamic
    trained_/2,                     % Event, Label
    recalled_/2.                    % Event, Type recalled when it was made

:- journal_persistent([episodic:trained_/2, episodic:recalled_/2]).

% The index of the episodes' types by day: computed, not stored (made at
% open by memory_types_reindex/0, kept inside the transactions that label
% and forget).
:- dynamic typed_/3.                % Type (label, else recalled), Day, Event

%!  memory_init is det.
%
%   Give the core frames their default recall policies (matching_init/0).
%   Run at every start; nothing is journaled.

memory_init :-
    matching_init.

%!  memory_observe_recall(+Iso, +Region, +Atoms, -Result) is det.
%
%   Observe a snapshot at local time Iso (memory_observe/5) and, if it
%   makes an event, recall it: Result is `none` or ev(Event, Critical,
%   Kind, Recall, Lines), Lines the explanation of Recall.  The type
%   recalled is kept with the event (memory_recalled/2), in the
%   snapshot's transaction.
%
%   @error domain_error(iso_8601_time, Iso) for a time that is not one.

memory_observe_recall(Iso, Region, Atoms, Result) :-
    must_be(atom, Iso),
    (   time_stamp(Iso, Secs)
    ->  true
    ;   domain_error(iso_8601_time, Iso)
    ),
    journal_transaction(observe_recall(Iso, Secs, Region, Atoms, Result)).

observe_recall(Iso, Secs, Region, Atoms, Result) :-
    memory_observe(Iso, Secs, Region, Atoms, R),
    (   R = event(E, C, K)
    ->  memory_recall(E, Recall),
        recall_parts(Recall, _, Type, _, _, _),
        (   Type == none
        ->  true
        ;   journal_assert(episodic:recalled_(E, Type)),
            retype(E)
        ),
        memory_explain(Recall, Lines),
        Result = ev(E, C, K, Recall, Lines)
    ;   Result = none
    ).

		 /*******************************
		 *           TRAINING           *
		 *******************************/

%!  memory_train(+Event, +Label) is det.
%
%   Train on the trainer's Label for Event, correcting the types that
%   match it now (memory_train/3 with a fresh recall).

memory_train(E, Label) :-
    must_be(atom, E),
    memory_recall(E, Recall),
    memory_train(E, Label, Recall).

%!  memory_train(+Event, +Label, +Recall) is det.
%
%   Train from the trainer's Label for Event, given what was recalled for
%   it: specialise every type that matched wrongly, then make Label a new
%   type or generalise it with Event.  One transaction.
%
%   @error existence_error(event, Event)
%   @error permission_error(train, labelled_event, Event) if it has a label

memory_train(E, Label, Recall) :-
    must_be(atom, E),
    must_be(atom, Label),
    (   memory_event(E, _, _, _, _)
    ->  true
    ;   existence_error(event, E)
    ),
    (   recall_parts(Recall, E0, _, _, Matches, _), E0 == E
    ->  true
    ;   domain_error(recall_of(E), Recall)
    ),
    (   trained_(E, L0)
    ->  format(string(Msg), "it was labelled ~w already", [L0]),
        throw(error(permission_error(train, labelled_event, E), context(_, Msg)))
    ;   true
    ),
    journal_transaction(
        ( journal_assert(episodic:trained_(E, Label)),
          retype(E),
          forall(( member(T-Path, Matches), T \== Label, event_type(T, G, _) ),
                 specialise(G, E, Path)),
          (   event_type(Label, G, _)
          ->  frame_intersection(G, E),
              induce_policy(G, E),
              event_type_seen(Label),
              event_type_index(Label)
          ;   frame_subclass(E, Label, G),
              event_type_add(Label, G)
          )
        )).

%!  memory_label(?Event, ?Label) is nondet.
%
%   Event was labelled Label by a trainer.

memory_label(E, L) :-
    trained_(E, L).

%!  memory_recalled(?Event, ?Type) is nondet.
%
%   Type was recalled for Event when it was made (memory_observe_recall/4);
%   an event recalled as no type has none.

memory_recalled(E, T) :-
    recalled_(E, T).

%!  memory_episode_type(?Event, ?Type) is nondet.
%
%   Type is the type of the episode Event: its label, else the type
%   recalled for it when it was made.

memory_episode_type(E, T) :-
    (   nonvar(E)
    ->  (   trained_(E, L) -> T = L ; recalled_(E, T) )
    ;   typed_(T, _, E)
    ).

%!  memory_typed_on(?Type, ?Day, ?Event) is nondet.
%
%   As memory_episode_type/2, for an Event that ended on Day
%   (event_on_day/2): the index a question about a type's latest episodes
%   walks.

memory_typed_on(T, D, E) :-
    typed_(T, D, E).

%!  memory_types_reindex is det.
%
%   Make the index of the episodes' types again (run when a memory is
%   opened; nothing is written).

memory_types_reindex :-
    memory_types_index_reset,
    findall(E, ( trained_(E, _) ; recalled_(E, _) ), Es0),
    sort(Es0, Es),
    maplist(retype, Es).

%!  memory_types_index_reset is det.
%
%   Drop the index of the episodes' types (a memory is closed).

memory_types_index_reset :-
    retractall(typed_(_, _, _)).

% The type index entry of E made again from its label or recalled type.
retype(E) :-
    retractall(typed_(_, _, E)),
    (   memory_episode_type(E, T), event_day(E, D)
    ->  assertz(typed_(T, D, E))
    ;   true
    ).

%!  memory_types(-Types) is det.
%
%   Types are Type-Count pairs of the event types in memory, sorted.

memory_types(Ts) :-
    findall(T-N, event_type(T, _, N), Ts0),
    sort(Ts0, Ts).

%!  memory_type(?Type, ?Generic, ?Count) is nondet.
%
%   Type's generic frame and how many labelled occurrences made it.

memory_type(T, G, N) :-
    event_type(T, G, N).

		 /*******************************
		 *            RULES             *
		 *******************************/

%!  memory_rules(+Type, -Lines) is det.
%
%   The recall policy of Type and those of the frames nested in it, as the
%   Prolog clauses the engine runs (rdr_clauses/2, policies.pl), each
%   policy once, after a comment line naming the frames that use it:
%   Lines of text that load into a plain swipl with policy_support.pl.
%
%   @error existence_error(event_type, Type)

memory_rules(Type, Lines) :-
    (   event_type(Type, G, N)
    ->  true
    ;   existence_error(event_type, Type)
    ),
    format(atom(Title), '~q (~d labelled occurrences)', [Type, N]),
    frame_rules(G, Title, Lines).

%!  frame_rules(+Generic, +Title, -Lines) is det.
%
%   As memory_rules/2 for any generic frame: its policy and those of the
%   frames nested in it, under a header naming Title.

frame_rules(G, Title, Lines) :-
    nested_generics(G, Gs),
    format(atom(H), '%% Recall policy of ~w, root first', [Title]),
    findall(P-F, ( member(F, [G|Gs]), policy_of(F, P) ), PFs),
    findall(P, member(P-_, PFs), Ps0),
    list_to_set(Ps0, Ps),
    findall(L, ( member(P, Ps),
                 findall(F, member(P-F, PFs), Fs),
                 policy_lines(P, Fs, L0),
                 member(L, L0) ), Body),
    Lines = [H, ':- use_module(library(policy_support)).'|Body].

policy_lines(P, Fs, ['', C|Cl]) :-
    atomic_list_concat(Fs, ', ', FText),
    format(atom(C), '%  policy ~q, used by ~w', [P, FText]),
    rdr_clauses(P, Cl).

% The nested generic frames whose policies the conditions of G's policy
% reach (through match(Slot) conditions), depth first.
nested_generics(G, Gs) :-
    policy_of(G, P),
    findall(S, ( rdr_rule(P, _, _, Conds, _), member(match(S), Conds) ), Ss0),
    sort(Ss0, Ss),
    findall(V, ( member(S, Ss), slot_values(G, S, Vs), member(V0, Vs),
                 ( is_list(V0) -> member(V, V0) ; V = V0 ),
                 is_frame(V), frame_kind(V, generic) ), Vs1),
    list_to_set(Vs1, Direct),
    findall(X, ( member(V, Direct), ( X = V ; nested_generics(V, Sub), member(X, Sub) ) ), Xs),
    list_to_set(Xs, Gs).

		 /*******************************
		 *          FORGETTING          *
		 *******************************/

%!  memory_forget_type(+Type) is det.
%
%   Forget the event type Type: its generic frames, their policies and
%   its index entries.  Its episodes stay, without their label.
%
%   @error existence_error(event_type, Type)

memory_forget_type(T) :-
    must_be(atom, T),
    (   event_type(T, G, _)
    ->  true
    ;   existence_error(event_type, T)
    ),
    generic_frames(G, Fs),
    journal_transaction(
        ( event_type_remove(T),
          findall(E, typed_(T, _, E), Typed),
          forall(trained_(E, T), journal_retract(episodic:trained_(E, T))),
          forall(recalled_(E, T), journal_retract(episodic:recalled_(E, T))),
          forall(member(E, Typed), retype(E)),
          forall(( member(F, Fs), rdr_exists(F) ), rdr_delete(F)),
          forall(member(F, Fs), frame_delete(F))
        )),
    induction_forget(Fs).

%!  generic_frames(+Generic, -Frames) is det.
%
%   Frames are Generic and the generic frames nested in it (through slot
%   values and the lists in them), parents before their parts: what
%   deleting a type deletes.

generic_frames(G, Fs) :-
    generic_frames([G], [G], Fs).

generic_frames([], Acc, Acc).
generic_frames([F|Queue], Acc0, Acc) :-
    findall(X, ( frame_own_values(F, _, Vs), member(V, Vs),
                 ( is_list(V) -> member(X, V) ; X = V ),
                 is_frame(X), frame_kind(X, generic), \+ memberchk(X, Acc0) ), Xs0),
    list_to_set(Xs0, Xs),
    append(Acc0, Xs, Acc1),
    append(Queue, Xs, Queue1),
    generic_frames(Queue1, Acc1, Acc).

%!  memory_forget_about(+Object, -Count) is det.
%
%   Forget the Count episodes that involve Object (an argument of a
%   literal of their action or intermediate actions), and remove them and
%   their actions' literals about Object as cornerstone cases: nothing of
%   the episodes stays.  The types keep their rules (forget a type that is
%   about Object with memory_forget_type/1), and the world keeps the
%   object.

memory_forget_about(O, N) :-
    must_be(atom, O),
    findall(E, event_about(O, E), Es0),
    sort(Es0, Es),
    length(Es, N),
    journal_transaction(forall(member(E, Es), forget_episode(E, O))).

%!  memory_forget_before(+Iso, -Count) is det.
%
%   Forget the Count episodes that ended before the local time Iso.  What
%   the types learned from them stays: an episode that is a cornerstone
%   case of a rule is kept as that case, no longer as an episode.
%
%   @error domain_error(iso_8601_time, Iso)

memory_forget_before(Iso, N) :-
    must_be(atom, Iso),
    (   time_stamp(Iso, Before)
    ->  true
    ;   domain_error(iso_8601_time, Iso)
    ),
    findall(E, ( memory_event(E, S, _, _, _), S < Before ), Es),
    length(Es, N),
    journal_transaction(forall(member(E, Es), forget_episode(E, keep_cases))).

forget_episode(E, keep_cases) :- !,
    forall(trained_(E, L), journal_retract(episodic:trained_(E, L))),
    forall(recalled_(E, T), journal_retract(episodic:recalled_(E, T))),
    retype(E),
    (   rdr_cornerstone(_, _, E)
    ->  events_forget(E, keep_case)
    ;   events_forget(E, purge)
    ).
forget_episode(E, About) :-
    forall(trained_(E, L), journal_retract(episodic:trained_(E, L))),
    forall(recalled_(E, T), journal_retract(episodic:recalled_(E, T))),
    retype(E),
    rdr_forget_case(E),
    (   frame_get(E, action, A)
    ->  forall(( ( F = A ; frame_get(A, preconditions, F) ; frame_get(A, effects, F) ),
                 mentions(F, About) ),
               rdr_forget_case(F))
    ;   true
    ),
    events_forget(E, purge).

% A predicate frame with About as an argument, or an action with one.
mentions(F, About) :-
    (   slot_values(F, arguments, [Args])
    ->  member(OF, Args), slot_values(OF, name, [About]), !
    ;   ( slot_values(F, preconditions, Ps) ; slot_values(F, effects, Ps) ),
        member(P, Ps), mentions(P, About), !
    ).
