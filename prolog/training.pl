:- module(training,
          [ training_start/2,           % +Exemplar, +Type
            training_train/4,           % +Type, +Frame, +Label, +Options
            training_ask/3,             % +Type, +Frame, -Conclusion
            training_ask_list/3,        % +Type, +Frames, -Conclusions
            training_rules/2,           % +Type, -Lines
            training_mode/1,            % ?Mode
            training_restart/2,         % +Type, +Exemplar
            training_leaf_values/2,     % +Frames, -PathValues
            training_with/3             % +Frame, +Edits, -Copy
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(apply)).
:- use_module(journal).
:- use_module(frames).
:- use_module(rdr).
:- use_module(matching).
:- use_module(induction).
:- use_module(episodic, [frame_rules/3, generic_frames/2]).

/** <module> Training a recall policy on frames, without a timeline

The frame-level training API of the induction experiments (thesis 6.2):
a type is started from an exemplar frame with no policy of its own, so
that it concludes no_match for every frame (false negatives start at
100%); it is then trained on a stream of frames labelled `match` or
`no_match`, and its policy can be asked about any frame.

```
?- frame_new(event, E1, [...]), training_start(E1, glass_breaks),
   training_train(glass_breaks, E2, match, []),
   training_ask(glass_breaks, E3, Conclusion).
```

Two modes (training_mode/1), given as the option mode(Mode):

  - `project` (the default): what the memory does with a labelled
    occurrence (episodic.pl).  A frame labelled match is intersected into
    the type (frame_intersection/2) and the rule over what is left is
    induced under the default (induce_policy/2), whatever the policy
    concluded; a frame labelled no_match that the policy matches gets an
    exception on a leaf path where it differs (specialise/3).
  - `thesis`: chapter 5 as written (induction.pl, "chapter 5 as
    written").  Only a wrong conclusion changes the policy: a missed match
    is intersected with thesis_intersection/2 and induced under the last
    rule that fired (thesis_induce/3); a wrong match gets an exception with
    the conditions of the rule that fired (thesis_specialise/3).

Each training step is one transaction.
*/

%!  training_mode(?Mode) is nondet.
%
%   The training modes: `project` and `thesis`.

training_mode(project).
training_mode(thesis).

%!  training_start(+Exemplar, +Type) is det.
%
%   Make Type a generic frame from the instance frame Exemplar (nested
%   frames copied, as for an event's first occurrence) whose policy is
%   only the default rule `if true then no_match`.
%
%   @error permission_error(create, frame, Type) if Type exists.

training_start(Exemplar, Type) :-
    must_be(atom, Type),
    must_be(atom, Exemplar),
    (   frame_exists(Type)
    ->  permission_error(create, frame, Type)
    ;   true
    ),
    journal_transaction(
        ( frame_subclass(Exemplar, Type, G),
          rdr_new(G, no_match, 'no policy of its own yet'),
          journal_assert(training:type_(G)) )).

%!  training_restart(+Type, +Exemplar) is det.
%
%   Start Type again from the instance frame Exemplar: its generic frames
%   and their policies are deleted and it is made as training_start/2
%   makes it, in one transaction.  Training by vote (pyengine.training)
%   restarts a type when the vote changes which observations it trusts.
%
%   @error existence_error(training_type, Type) unless training_start/2
%   made Type.

training_restart(Type, Exemplar) :-
    must_be_type(Type),
    must_be(atom, Exemplar),
    generic_frames(Type, Fs),
    journal_transaction(
        ( journal_retract(training:type_(Type)),
          forall(( member(F, Fs), rdr_exists(F) ), rdr_delete(F)),
          forall(member(F, Fs), frame_delete(F)),
          training_start(Exemplar, Type) )),
    induction_forget(Fs).

%!  training_leaf_values(+Frames, -PathValues) is det.
%
%   PathValues lists Path-ValueLists for every leaf path (leaf_paths/4,
%   see below) of any of Frames outside the slots induction never makes
%   conditions (unconditioned/1: connected events, other information,
%   calendar fields, the start, parameters), Path as the list of its
%   slots and selectors from the frame down (`[action, effects, on(1),
%   class]`) and ValueLists holding each frame's sorted values at Path
%   ([] where it has none), in the order of Frames: what a vote over the
%   frames counts.  The leaves include a predicate's arity
%   (`predicate_slots(true)`) and a value once for each list item that
%   has it (`items(true)`: two `holding` effects give `[robot, robot]` at
%   `[action, effects, holding(1), class]`), so that an observation that
%   lost one of two like items differs from the others.

training_leaf_values(Frames, PVs) :-
    must_be(list(atom), Frames),
    maplist(frame_leaf_values, Frames, Groups),
    findall(P, ( member(G, Groups), member(P-_, G) ), Ps0),
    sort(Ps0, Ps),
    findall(P-VLs, ( member(P, Ps), maplist(group_values(P), Groups, VLs) ), PVs).

% frame_leaf_values(+Frame, -Groups): Steps-Values of Frame's leaves,
% Values sorted with their duplicates
frame_leaf_values(F, Groups) :-
    findall(S, unconditioned(S), Exclude),
    leaf_paths(F, Exclude, [items(true), predicate_slots(true)], PVs0),
    findall(Steps-V, ( member(P-V, PVs0), path_steps(P, Steps) ), PVs1),
    msort(PVs1, PVs),
    group_pairs_by_key(PVs, Groups).

group_values(P, Groups, Vs) :-
    (   memberchk(P-Vs0, Groups) -> Vs = Vs0 ; Vs = [] ).

%!  training_with(+Frame, +Edits, -Copy) is det.
%
%   Copy is a new instance frame, of Frame's first parent, with the own
%   values of the instance Frame except at the leaf paths Edits names.
%   Edits is a list of Path-Values, Path a leaf path as a list of steps
%   (as training_leaf_values/2 gives them; a step into a predicate's own
%   slot is its name, `[effects, holding, arity]`) and Values the values
%   the copy has there: none (`[]`) removes the path's values, a list of
%   one or more replaces them (all of them, for a multivalued slot; a
%   slot Frame does not have is added).  The nested frames a path goes
%   into are copied, the others shared; a frame reached by two such
%   paths is copied once for each.  A value the copy inherits or
%   computes is not removed, and a path that leads nowhere in Frame
%   changes nothing.  Training by vote trains a type on such copies: one
%   without what the vote found irrelevant though every observation it
%   trusts has it, and one standing in for an observation of a genuine
%   alternative that noise changed elsewhere.
%
%   @error domain_error(instance_frame, Frame) unless Frame is an instance.
%   @error domain_error(values_of_one, Path-Values) when Values has two
%   different values for a slot that holds one (the same value repeated, as
%   training_leaf_values/2 gives it once for each list item, is one).

training_with(F, Edits, C) :-
    must_be(atom, F),
    must_be(list, Edits),
    maplist(must_be_edit, Edits),
    (   frame_kind(F, instance)
    ->  true
    ;   domain_error(instance_frame, F)
    ),
    journal_transaction(copy_with(F, Edits, C)).

must_be_edit(Edit) :-
    (   Edit = Path-Values
    ->  must_be(list(callable), Path),
        must_be(list, Values)
    ;   type_error(pair, Edit)
    ).

copy_with(F, Edits, C) :-
    frame_parents(F, [P|_]),
    findall(S=V, ( frame_own_values(F, S, Vs),
                   slot_with(F, S, Vs, Edits, V) ), Pairs0),
    findall(S=V, ( member([S]-New, Edits), New \== [],
                   \+ frame_own_values(F, S, _),
                   slot_value(F, S, New, V) ), Added),
    append(Pairs0, Added, Pairs),
    frame_new(P, C, Pairs).

% slot_with(+Frame, +Slot, +Values, +Edits, -Value): the value of Slot in
% the copy (a list for a multivalued slot); fails when it has none
slot_with(F, S, Vs, Edits, V) :-
    (   memberchk([S]-New, Edits)
    ->  New \== [],
        slot_value(F, S, New, V)
    ;   findall(Rest-New, member([S|Rest]-New, Edits), Subs),
        maplist(item_with(Subs), Vs, Vs1),
        slot_value(F, S, Vs1, V)
    ).

slot_value(F, S, Vs, V) :-
    (   slot_multivalued(F, S)
    ->  V = Vs
    ;   sort(Vs, [V])               % one value, maybe once for each list item
    ->  true
    ;   domain_error(values_of_one, [S]-Vs)
    ).

item_with([], X, X) :- !.
item_with(Subs, X, Y) :-
    is_frame(X),
    !,
    (   predicate_parts(X, Name, Args)
    ->  predicate_with(X, Name, Args, Subs, Y)
    ;   copy_with(X, Subs, Y)
    ).
item_with(_, X, X).

% A predicate is reached through the selectors of its arguments (`on(2)`)
% and of its own slots (`on`), both signed as it is.
predicate_with(X, Name, Args, Subs, Y) :-
    predicate_sign(X, Neg),
    signed(Neg, Name, OwnSel),
    findall([PS]-New, ( member([Sel, PS]-New, Subs), Sel == OwnSel ), Own),
    findall(K-(Rest-New), ( member([Sel|Rest]-New, Subs), Rest \== [],
                            selector(Sel, Name, Neg, K) ), ArgSubs),
    (   Own == [], ArgSubs == []
    ->  Y = X
    ;   frame_parents(X, [P|_]),
        findall(S=V, ( frame_own_values(X, S, Vs),
                       (   S == arguments
                       ->  foldl(argument_with(ArgSubs), Args, As, 1, _),
                           V = As
                       ;   slot_with(X, S, Vs, Own, V)
                       ) ), Pairs),
        frame_new(P, Y, Pairs)
    ).

argument_with(ArgSubs, A, A1, K, K1) :-
    K1 is K + 1,
    findall(Sub, member(K-Sub, ArgSubs), Subs),
    item_with(Subs, A, A1).

%!  training_ask(+Type, +Frame, -Conclusion) is det.
%
%   Conclusion (`match` or `no_match`) of Type's policy for Frame.
%
%   @error existence_error(training_type, Type) unless training_start/2
%   made Type.

training_ask(Type, Frame, Conclusion) :-
    must_be_type(Type),
    must_be(atom, Frame),
    frames_match(Type, Frame, Conclusion, _).

%!  training_ask_list(+Type, +Frames, -Conclusions) is det.
%
%   Conclusions are those of Type's policy for each of Frames, in order
%   (training_ask/3 over a list: one call for a whole test set).

training_ask_list(Type, Frames, Conclusions) :-
    must_be_type(Type),
    must_be(list(atom), Frames),
    maplist(frame_conclusion(Type), Frames, Conclusions).

frame_conclusion(Type, Frame, Conclusion) :-
    frames_match(Type, Frame, Conclusion, _).

%!  training_rules(+Type, -Lines) is det.
%
%   Type's policy and those of its nested frames as Prolog clauses (as
%   memory_rules/2 prints an event type's).

training_rules(Type, Lines) :-
    must_be_type(Type),
    format(atom(Title), '~q (trained on frames)', [Type]),
    frame_rules(Type, Title, Lines).

%!  training_train(+Type, +Frame, +Label, +Options) is det.
%
%   Train Type's policy on Frame labelled Label (`match` or `no_match`).
%   Options:
%
%     - mode(+Mode): see training_mode/1 (default `project`);
%     - changed(-Changed): `false` if the step left every stored fact as
%       it was, so that every conclusion stays the same; `true` if it may
%       have changed one (the type's frames, its policy or a cornerstone).
%
%   @error existence_error(training_type, Type) unless training_start/2
%   made Type.
%   @error domain_error(training_mode, Mode) for an unknown mode.

training_train(Type, Frame, Label, Options) :-
    must_be_type(Type),
    must_be(atom, Frame),
    (   memberchk(Label, [match, no_match])
    ->  true
    ;   must_be(atom, Label),
        domain_error(oneof([match, no_match]), Label)
    ),
    must_be(list, Options),
    option(mode(Mode), Options, project),
    (   training_mode(Mode)
    ->  true
    ;   must_be(atom, Mode),
        domain_error(training_mode, Mode)
    ),
    frames_match(Type, Frame, Concl, Path),
    journal_generation(G0),
    journal_transaction(update(Mode, Label, Concl, Type, Frame, Path)),
    (   option(changed(Changed), Options)
    ->  journal_generation(G),
        ( G == G0 -> Changed = false ; Changed = true )
    ;   true
    ).

% update(+Mode, +Label, +Concluded, +Type, +Frame, +Path)
update(project, match, _, G, F, _) :-
    frame_intersection(G, F),
    induce_policy(G, F).
update(project, no_match, match, G, F, Path) :-
    specialise(G, F, Path).
update(thesis, match, no_match, G, F, Path) :-
    thesis_intersection(G, F),
    thesis_induce(G, F, Path).
update(thesis, no_match, match, G, F, Path) :-
    thesis_specialise(G, F, Path).
update(_, Label, Label, _, _, _).        % right already: nothing to learn

% Only a type made by training_start/2 is trained or asked: training
% changes the type's frames, and those of another generic frame may be
% shared (a benchmark's types share nested frames).
:- dynamic type_/1.                         % Type
:- journal_persistent([training:type_/1]).

must_be_type(Type) :-
    must_be(atom, Type),
    (   type_(Type)
    ->  true
    ;   existence_error(training_type, Type)
    ).
