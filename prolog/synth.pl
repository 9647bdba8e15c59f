:- module(synth,
          [ synth_load/2,               % +File, -EventTypes
            synth_match_rules/2,        % +Generic, -Rules
            synth_instance/3,           % +Generic, +Options, -Instance
            synth_instances/5,          % +Generic, +N, +Options, -Instances, -Rejected
            synth_noisy/3,              % +Instance, +Options, -Copy
            synth_sequence/2,           % ?Name, ?Types
            synth_leaves/2,             % +Frame, -Leaves
            synth_reset/0
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(random)).
:- use_module(library(yall)).
:- use_module(journal).
:- use_module(frames).
:- use_module(rdr).
:- use_module(matching).
:- use_module(ontology, [ontology_read_terms/3]).

/** <module> Synthesising instances of benchmark event types (thesis 6.2.2)

A benchmark file (ontology/benchmark/, read term by term, never
consulted) describes event types as generic frames with the values of a
first observation, each with a hand-crafted recall policy and the legal
values of its slots:

```
frame(glass_breaks, event, [action=glass_breaks_action, end_time=glass_breaks_time]).
frame(glass_breaks_time, time, [weekday=monday, part_of_day=morning, hour=9]).
policy(glass_breaks, if([], no_match, [if([match(action)], match, [])])).
legal(glass_breaks_time, weekday, one_of([monday, tuesday, wednesday])).
legal(glass_breaks_time, hour, between(0, 23)).
event_type(glass_breaks).
```

  - frame(Name, Parent, Values): a generic frame below Parent (a frame of
    the core ontology or of the file) with Values, `Slot = Value`; a value
    naming a frame of the file is that nested generic frame; the value of
    a multivalued slot is the list of its items.
  - policy(Name, Tree): Name's recall policy as a Ripple-Down Rule,
    `if(Conditions, Conclusion, Exceptions)` from the root down; the
    conditions are match(Slot) and mismatch(Slot).  A frame without one
    uses the policy it inherits.
  - legal(Name, Slot, Spec): the values an instance may have in Slot,
    `one_of(Values)` or `between(Low, High)` (the thesis's rule frame;
    nested frames have their own; a frame without one for a slot uses
    its nearest ancestor's).  A slot without any keeps its value.
  - event_type(Name): a type to synthesise and learn.
  - sequence(Name, Types): a sequence type, event types of the file in
    order, each after the first linked to the one before through its
    connected_events (its event-sequence length, ESL, is their number).

synth_instance/3 is synthesiseInstance (algorithms 48 to 53) with these
corrections: every rule of the policy that concludes
match is found (exceptions and alternatives, synth_match_rules/2); one is
chosen; a slot the rule's conditions (and its ancestors') match keeps the
generic's value, a mismatched one gets another legal value, any other slot
a random legal value; a nested frame is synthesised from its own policy;
a multivalued slot the rule matches gets 1..n of the generic's items, one
it does not 0..n items made from their frames with every slot random.
The policies are never changed.  Randomness is library(random)'s:
set_random(seed(S)) makes a run reproducible.
*/

%!  synth_load(+File, -EventTypes) is det.
%
%   Load the benchmark File into the knowledge base: its frames, policies
%   and legal values, in one transaction.  EventTypes are its
%   event_type/1 names, in file order.  A term that is not one of the
%   five, a frame that cannot be made, a type that is no frame of it or a
%   sequence of something else than its types raises an error naming the
%   file and line; nothing of File is kept.

synth_load(File, Types) :-
    ontology_read_terms(File, synth:known_term, Terms),
    journal_transaction(
        ( forall(member(L-frame(N, P, _), Terms), at_line(File, L, frame_define(N, [P], []))),
          forall(member(L-frame(N, _, Vs), Terms), at_line(File, L, put_values(N, Vs))),
          forall(member(L-policy(N, Tree), Terms), at_line(File, L, put_policy(N, Tree))),
          forall(member(L-legal(N, S, Spec), Terms), at_line(File, L, put_legal(N, S, Spec))),
          forall(member(L-frame(N, _, _), Terms), at_line(File, L, acyclic(N, []))),
          findall(T, member(_-event_type(T), Terms), Types),
          forall(member(L-event_type(T), Terms), at_line(File, L, must_be_generic(T))),
          forall(member(L-sequence(N, Ts), Terms),
                 at_line(File, L, put_sequence(N, Ts, Types))) )).

:- public known_term/1.
known_term(frame(N, P, Vs)) :- atom(N), atom(P), is_list(Vs).
known_term(policy(N, _)) :- atom(N).
known_term(legal(N, S, _)) :- atom(N), atom(S).
known_term(event_type(N)) :- atom(N).
known_term(sequence(N, Ts)) :- atom(N), is_list(Ts).

at_line(File, Line, Goal) :-
    catch(Goal, error(E, _), throw(error(E, file(File, Line, -1, _)))).

put_values(N, Vs) :-
    forall(member(Item, Vs),
           (   Item = (Slot=V), atom(Slot)
           ->  (   slot_multivalued(N, Slot)
               ->  must_be(list, V), frame_set(N, Slot, V)
               ;   frame_set(N, Slot, [V])
               )
           ;   domain_error(slot_value, Item)
           )).

% A frame of the file nested in itself (through the values of its slots)
% would be synthesised for ever.
acyclic(N, Above) :-
    (   memberchk(N, Above)
    ->  reverse([N|Above], Cycle),
        domain_error(acyclic_nesting, Cycle)
    ;   forall(nested_frame(N, X), acyclic(X, [N|Above]))
    ).

nested_frame(N, X) :-
    frame_own_values(N, _, Vs),
    member(V, Vs),
    (   is_list(V) -> member(X, V) ; X = V ),
    atom(X), frame_kind(X, generic).

must_be_generic(T) :-
    (   frame_kind(T, generic) -> true ; existence_error(generic_frame, T) ).

put_sequence(N, Ts, Types) :-
    (   Ts == []
    ->  domain_error(non_empty_list, Ts)
    ;   true
    ),
    forall(member(T, Ts),
           (   memberchk(T, Types) -> true ; existence_error(event_type, T) )),
    forall(sequence_(N, Old), journal_retract(synth:sequence_(N, Old))),
    journal_assert(synth:sequence_(N, Ts)).

%!  synth_sequence(?Name, ?Types) is nondet.
%
%   A sequence type of a loaded benchmark and its event types, in order.

synth_sequence(N, Ts) :-
    sequence_(N, Ts).

:- dynamic sequence_/2.                     % Name, Types
:- journal_persistent([synth:sequence_/2]).

put_policy(N, Tree) :-
    must_be_generic(N),
    (   Tree = if(Conds, Concl, Children)
    ->  true
    ;   domain_error(benchmark_policy, Tree)
    ),
    (   Conds == []
    ->  true
    ;   domain_error(root_without_conditions, Conds)
    ),
    (   rdr_exists(N) -> rdr_delete(N) ; true ),
    rdr_new(N, Concl, 'hand-crafted (6.2.2.1)'),
    rdr_root(N, Root),
    put_children(N, Root, Children).

put_children(N, Parent, Children) :-
    must_be(list, Children),
    forall(member(Child, Children), put_rule(N, Parent, Child)).

put_rule(N, Parent, Rule) :-
    (   Rule = if(Conds, Concl, Children)
    ->  true
    ;   domain_error(benchmark_rule, Rule)
    ),
    must_be(list, Conds),
    maplist(must_be_condition, Conds),
    must_be(oneof([match, no_match]), Concl),
    rdr_add(N, Parent, Conds, Concl, 'hand-crafted (6.2.2.1)', Id),
    put_children(N, Id, Children).

must_be_condition(match(S)) :- !, must_be(atom, S).
must_be_condition(mismatch(S)) :- !, must_be(atom, S).
must_be_condition(C) :- domain_error(benchmark_condition, C).

% The legal values are kept as facts of this module, with the frames.
:- dynamic legal_/3.                        % Frame, Slot, Spec
:- journal_persistent([synth:legal_/3]).

put_legal(N, S, Spec) :-
    must_be_generic(N),
    (   frame_slot(N, S, _) -> true ; existence_error(slot, N:S) ),
    must_be_spec(Spec),
    forall(legal_(N, S, Old), journal_retract(synth:legal_(N, S, Old))),
    journal_assert(synth:legal_(N, S, Spec)).

must_be_spec(one_of(Vs)) :- !,
    must_be(list, Vs),
    (   Vs == [] -> domain_error(non_empty_list, Vs) ; true ).
must_be_spec(between(L, H)) :- !, must_be(integer, L), must_be(integer, H),
    (   L =< H -> true ; domain_error(range, between(L, H)) ).
must_be_spec(Spec) :- domain_error(legal_values, Spec).

		 /*******************************
		 *     SPLITTING A POLICY       *
		 *******************************/

%!  synth_match_rules(+Generic, -Rules) is det.
%
%   splitRule (algorithm 50), walking the whole tree: every rule of
%   Generic's policy that concludes match, as Id-Conditions where
%   Conditions are its own and those of every rule above it.

synth_match_rules(G, Rules) :-
    policy_of(G, P),
    rdr_root(P, Root),
    findall(Id-Conds, rule_below(P, Root, [], Id, Conds), Rules).

rule_below(P, Parent, Above, Id, Conds) :-
    rdr_children(P, Parent, Children),
    member(Child, Children),
    rdr_rule(P, Child, _, Own, Concl),
    append(Above, Own, All),
    (   Concl == match, Id = Child, Conds = All
    ;   rule_below(P, Child, All, Id, Conds)
    ).

		 /*******************************
		 *          SYNTHESIS           *
		 *******************************/

%!  synth_instance(+Generic, +Options, -Instance) is det.
%
%   synthesiseInstance (algorithm 49): a new instance frame of Generic's
%   parent (so that it inherits none of Generic's values), its slots
%   chosen as the module documentation says.  Options: none yet.
%
%   @error existence_error(match_rule, Generic) if its policy has no rule
%   that concludes match.

synth_instance(G, Options, I) :-
    must_be(list, Options),
    synth_match_rules(G, Rules),
    (   Rules == []
    ->  existence_error(match_rule, G)
    ;   random_member(_-Conds, Rules)
    ),
    new_frame(G, G, slot_value(G, Conds), I).

% new_frame(+Source, +Generic, :Step, -Instance): a new instance of
% Source's parent, its slots made from Source's by
% call(Step, Slot-Values, Pairs0, Pairs); made from Generic.
new_frame(F, G, Step, I) :-
    findall(S-Vs, frame_own_values(F, S, Vs), SVs),
    foldl(Step, SVs, Pairs, []),
    made_frame(F, G, Pairs, I).

made_frame(F, G, Pairs, I) :-
    frame_parents(F, [Parent|_]),
    frame_new(Parent, I, Pairs),
    assertz(origin_(I, G)),
    (   origin_generic_(G)
    ->  true
    ;   assertz(origin_generic_(G))
    ).

% origin_(Instance, Generic): the generic frame a synthesised frame was
% made from; origin_generic_(Generic): one that has such a frame (found
% without a scan of every synthesised frame).  Both are undone with a
% rejected instance's transaction; synth_reset/0 forgets them, kb.pl calls
% it when the knowledge base is closed.
:- dynamic origin_/2, origin_generic_/1.

%!  synth_leaves(+Frame, -Leaves) is det.
%
%   Leaves is the sorted list of Path=Value texts (`~q`) of every leaf of
%   Frame, through nested frames and predicate arguments (leaf_paths/3,
%   nothing excluded): the frame as a case-retrieval baseline sees it, a
%   set of attribute-value pairs.

synth_leaves(F, Leaves) :-
    must_be(atom, F),
    (   frame_exists(F) -> true ; existence_error(frame, F) ),
    leaf_paths(F, [], PVs),
    findall(T, ( member(P-V, PVs), format(atom(T), '~q=~q', [P, V]) ), Ts),
    sort(Ts, Leaves).

%!  synth_reset is det.
%
%   Forget which generic frame each synthesised frame was made from.

synth_reset :-
    retractall(origin_(_, _)),
    retractall(origin_generic_(_)).

% slot_value(+Generic, +Conds, +Slot-Values)// : Slot=Value pairs; Conds
% `none` is no rule at all, every slot random (random_item/2)
slot_value(G, Conds, S-GVs, Pairs0, Pairs) :-
    (   slot_multivalued(G, S)
    ->  items(G, Conds, S, GVs, Items),
        Pairs0 = [S=Items|Pairs]
    ;   GVs = [GV],
        value(G, Conds, S, GV, V)
    ->  Pairs0 = [S=V|Pairs]
    ;   Pairs0 = Pairs
    ).

% synthesiseSlot (algorithm 51) and chooseSlotValue (52); a nested frame
% whose policy never concludes match has nothing to keep: all random.
value(_, Conds, _, GV, V) :-
    is_frame(GV), frame_kind(GV, generic), !,
    (   Conds \== none, synth_match_rules(GV, [_|_])
    ->  synth_instance(GV, [], V)
    ;   random_item(GV, V)
    ).
value(_, Conds, S, GV, V) :-
    is_list(GV), !,                 % an ordered list: a predicate's arguments
    (   in_rule(match(S), Conds)
    ->  maplist(element, GV, V)
    ;   maplist(random_item, GV, V)
    ).
value(G, Conds, S, GV, V) :-
    (   in_rule(match(S), Conds)
    ->  V = GV
    ;   in_rule(mismatch(S), Conds)
    ->  other_legal(G, S, GV, V)
    ;   random_legal(G, S, GV, V)
    ).

% synthesiseList (algorithm 53): 1..n of the items when the rule matches
% the slot, else 0..n items with every slot random
items(G, Conds, S, GVs, Items) :-
    length(GVs, N),
    (   in_rule(match(S), Conds), N > 0
    ->  random_between(1, N, K),
        random_subset(K, GVs, Chosen),
        maplist(value(G, Conds, S), Chosen, Items)
    ;   random_between(0, N, K),
        random_subset(K, GVs, Chosen),
        maplist(random_item, Chosen, Items)
    ).

% An element of a matched ordered list: a frame is synthesised from its
% own policy, a value kept.
element(GV, V) :-
    (   is_frame(GV), frame_kind(GV, generic)
    ->  value(GV, [], none, GV, V)
    ;   V = GV
    ).

% An item made with no rule at all (algorithm 53's resetMatchRule): every
% slot of a frame random, a value kept.
in_rule(C, Conds) :-
    Conds \== none,
    memberchk(C, Conds).

random_item(GV, V) :-
    (   is_frame(GV), frame_kind(GV, generic)
    ->  new_frame(GV, GV, slot_value(GV, none), V)
    ;   V = GV
    ).

random_subset(K, Xs, Subset) :-
    random_permutation(Xs, Shuffled),
    length(Subset0, K),
    append(Subset0, _, Shuffled),
    % in the generic's order
    include([X]>>memberchk(X, Subset0), Xs, Subset).

random_legal(G, S, GV, V) :-
    (   legal(G, S, Spec)
    ->  random_spec(Spec, V)
    ;   V = GV
    ).

other_legal(G, S, GV, V) :-
    (   legal(G, S, Spec), spec_values(Spec, Vs),
        exclude(==(GV), Vs, Others), Others \== []
    ->  random_member(V, Others)
    ;   V = GV                      % nothing else is legal: the rule cannot hold
    ).

% The legal values of a slot: the frame's own, else an ancestor's.
legal(G, S, Spec) :-
    (   legal_(G, S, Spec0)
    ->  Spec = Spec0
    ;   frame_ancestors(G, As), member(A, As), legal_(A, S, Spec0)
    ->  Spec = Spec0
    ).

random_spec(one_of(Vs), V) :- random_member(V, Vs).
random_spec(between(L, H), V) :- random_between(L, H, V).

spec_values(one_of(Vs), Vs).
spec_values(between(L, H), Vs) :- numlist(L, H, Vs).

		 /*******************************
		 *            STRESS            *
		 *******************************/

%!  synth_noisy(+Instance, +Options, -Copy) is det.
%
%   Copy is a synthesised Instance with the stress of 6.2.3.1 (the
%   instance is left as it was; a nested frame the noise leaves as it was
%   is shared, not copied).  Options:
%
%     - missing(P): each leaf value and list item the policy of its frame
%       tests (match(S) or mismatch(S) in any rule) is, with probability
%       P, wrong (another legal value) or, for a list item or a value with
%       no other legal one, missing;
%     - distraction(D): objects, each made with every slot random from a
%       generic object frame that synthesis has made instances of, are
%       added to the copy's other_information until they add round(D * L)
%       leaves or more (an object without leaves counts as one), L the
%       leaves of Instance's generic frame (leaf_paths/3): correct
%       observations that are not relevant, D the information added over
%       the generic's (6.2.3.1).

synth_noisy(I, Options, C) :-
    must_be(list, Options),
    option(missing(M), Options, 0),
    option(distraction(D), Options, 0),
    must_be(between(0.0, 1.0), M),
    must_be(between(0.0, 1.0), D),
    (   origin_(I, G)
    ->  true
    ;   domain_error(synthesised_frame, I)
    ),
    noisy(I, M, C0),
    leaf_paths(G, [], Leaves),
    length(Leaves, L),
    K is round(D * L),
    distract(C0, K, C).

% noisy(+Frame, +P, -Copy): Frame's copy with the noise; noisy_part(+Frame,
% +P, -Part): a nested frame's, which is Frame itself when the noise changed
% nothing in it (a copy of the event need not copy what it shares with the
% instance: most of a long chain of connected events)
noisy(F, M, C) :-
    origin_(F, G),
    new_frame(F, G, noisy_slot(G, M), C).

noisy_part(F, M, C) :-
    origin_(F, G),
    findall(S-Vs, frame_own_values(F, S, Vs), SVs),
    foldl(noisy_slot(G, M), SVs, Pairs, []),
    (   unchanged(SVs, Pairs)
    ->  C = F
    ;   made_frame(F, G, Pairs, C)
    ).

unchanged([], []).
unchanged([S-Vs|SVs], [S=V|Pairs]) :-
    (   is_list(V), V == Vs
    ->  true
    ;   Vs == [V]
    ),
    unchanged(SVs, Pairs).

noisy_slot(G, M, S-Vs, Pairs0, Pairs) :-
    (   slot_multivalued(G, S)
    ->  exclude(missing_item(G, S, M), Vs, Kept),
        maplist(noisy_element(M), Kept, Vs1),
        Pairs0 = [S=Vs1|Pairs]
    ;   Vs = [V],
        noisy_value(G, S, M, V, Out)
    ->  (   Out = value(V1)
        ->  Pairs0 = [S=V1|Pairs]
        ;   Pairs0 = Pairs          % missing: a value with no other legal one
        )
    ;   Pairs0 = Pairs
    ).

missing_item(G, S, M, _) :-
    tested(G, S),
    random_float < M.

% noisy_value(+Generic, +Slot, +P, +Value, -Out): Out is value(V1) or
% `missing`
noisy_value(G, S, M, V, Out) :-
    (   atom(V), origin_(V, _)
    ->  noisy_part(V, M, V1), Out = value(V1)
    ;   is_list(V)
    ->  maplist(noisy_element(M), V, V1), Out = value(V1)
    ;   tested(G, S), random_float < M
    ->  (   other_legal(G, S, V, V1), V1 \== V
        ->  Out = value(V1)         % wrong
        ;   Out = missing           % no other legal value
        )
    ;   Out = value(V)
    ).

noisy_element(M, V, V1) :-
    (   atom(V), origin_(V, _)
    ->  noisy_part(V, M, V1)
    ;   V1 = V
    ).

tested(G, S) :-
    policy_of(G, P),
    rdr_rule(P, _, _, Conds, _),
    ( memberchk(match(S), Conds) ; memberchk(mismatch(S), Conds) ), !.

distract(C, 0, C) :- !.
distract(C0, K, C) :-
    findall(O, ( origin_generic_(O), frame_isa(O, object) ), Os0),
    sort(Os0, Os),
    (   Os == []
    ->  C = C0
    ;   random_objects(Os, K, Extra),
        frame_values(C0, other_information, Old),
        append(Old, Extra, New),
        frame_set(C0, other_information, New),
        C = C0
    ).

% random_objects(+Generics, +K, -Objects): random objects of Generics
% until they have K leaves or more
random_objects(_, K, []) :-
    K =< 0, !.
random_objects(Generics, K, [X|Xs]) :-
    random_member(O, Generics),
    random_item(O, X),
    (   atom(X), frame_exists(X)
    ->  leaf_paths(X, [], Leaves),
        length(Leaves, N0)
    ;   N0 = 1
    ),
    K1 is K - max(N0, 1),
    random_objects(Generics, K1, Xs).

%!  synth_instances(+Generic, +N, +Options, -Instances, -Rejected) is det.
%
%   synthesiseInstances (algorithm 48) with rejection sampling: N
%   instances of Generic that its own policy matches and that no policy
%   of the frames in option others(Frames) matches; Rejected is how many
%   were synthesised and dropped on the way (each one's frames are
%   undone, a transaction that fails; called inside a transaction of the
%   caller's, which a nested one joins, they stay until it ends).  Gives
%   up with a resource error after 100 * N rejections.

synth_instances(G, N, Options, Instances, Rejected) :-
    must_be(nonneg, N),
    option(others(Others), Options, []),
    must_be(list(atom), Others),
    Limit is 100 * max(N, 1),
    collect(G, N, Others, Limit, Instances, 0, Rejected).

collect(_, 0, _, _, [], R, R) :- !.
collect(G, N, Others, Limit, Is, R0, R) :-
    (   R0 > Limit
    ->  resource_error(synth_rejections(G, R0))
    ;   true
    ),
    (   journal_transaction(( synth_instance(G, [], I), accepted(G, Others, I) ))
    ->  Is = [I|Is1], N1 is N - 1,
        collect(G, N1, Others, Limit, Is1, R0, R)
    ;   R1 is R0 + 1,
        collect(G, N, Others, Limit, Is, R1, R)
    ).

accepted(G, Others, I) :-
    frames_match(G, I, match, _),
    \+ ( member(O, Others), O \== G, frames_match(O, I, match, _) ).
