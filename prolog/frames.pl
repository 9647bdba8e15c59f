:- module(frames,
          [ frame_define/3,             % +Name, +Parents, +SlotSpecs
            frame_new/3,                % +Generic, ?Name, +SlotValues
            frame_add_parent/2,         % +Frame, +Parent
            frame_delete/1,             % +Frame
            frame_exists/1,             % ?Frame
            frame_kind/2,               % ?Frame, ?Kind
            frame_computed/1,           % +Frame
            frame_parents/2,            % +Frame, -Parents
            frame_ancestors/2,          % +Frame, -Ancestors
            frame_isa/2,                % +Frame, +Ancestor
            frame_children/2,           % +Generic, -Children
            frame_instances/2,          % +Generic, -Instances
            frame_slot/3,               % +Frame, ?Slot, -Facets
            frame_slot_names/2,         % +Frame, -Slots
            slot_multivalued/2,         % +Frame, +Slot
            frame_put/3,                % +Frame, +Slot, +Value
            frame_set/3,                % +Frame, +Slot, +Values
            frame_remove/3,             % +Frame, +Slot, +Value
            frame_get/3,                % +Frame, +Slot, -Value
            frame_values/3,             % +Frame, +Slot, -Values
            frame_slot_values/3,        % +Frame, +Slot, -Values
            frame_own_values/3,         % +Frame, ?Slot, -Values
            frame_describe/2,           % +Frame, -Description
            frame_subclass/3,           % +Instance, ?Name, -Generic
            frame_origin/2,             % ?Generic, ?Instance
            values_match/3,             % +Multivalued, +Values1, +Values2
            frames_reset/0,
            frames_cache_reset/0,
            frames_generation/1,        % -Generation
            frames_computed_new/1,      % +Frame
            frames_volatile_reads/1     % -Count
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(journal).
:- use_module(cache).

/** <module> Frames: generic and instance frames with slots

The frame system of the thesis (section 4.2.2), in the manner of FrameScript.
A *generic* frame stands for a class, an *instance* frame for one individual.
Frames are linked by `isa`: a generic frame may have several generic
parents, an instance has the generic frame(s) it was made from.

A generic frame declares slots with facets:

  - `multivalued`: the slot holds any number of items, which are
    *alternatives* (section 4.3.1): two multivalued slots match when they
    share an item.  A list held as the one value of a single-valued slot is
    a *conjunction*: it matches only a list with the same members.
  - `type(Type)`: the values are frames that are (or descend from) the
    generic frame Type, or any frame for `type(frame)`, or else data of a
    library(error) type such as `atom` or `between(1,12)`.
  - `one_of(List)`: the value is one of List.
  - `default(Value)`: the value when none is stored or inherited
    (for a multivalued slot, the list of items).
  - `if_new(Closure)`: called as call(Closure, Frame, Value) when an
    instance is created without a value for the slot; Value is stored.
  - `if_needed(Closure)`: called as call(Closure, Frame, Value) when the
    value is asked for and none is stored or inherited; not stored.
  - `doc(Text)`: a description of the slot.

The value of a slot is found in this order: the frame's own value(s); those
of the nearest ancestor that has any (depth first, parents in order); the
slot's `if_needed` procedure; its `default`.

Frame data are persistent facts (see journal.pl).  Mutating predicates run
as one journal transaction each.

A *computed* frame is an instance whose parent and slot values follow from
its name, given by the multifile hook computed_frame/3 (events.pl makes
its time frames so: `time_2026_3_2_8_40` is 08:40 on 2 March 2026).  It
is stored nowhere, cannot be changed, and is not enumerated by
frame_exists/1 or frame_instances/2; everything else treats it as any
other instance.

```
?- frame_define(person, [], [name, year_of_birth-[type(integer)],
                             age-[if_needed(frames_test:age)]]),
   frame_new(person, jane, [name='Jane Doe', year_of_birth=1990]),
   frame_get(jane, name, N).
N = 'Jane Doe'.
```
*/

:- meta_predicate
    frame_define(+, +, :).

:- multifile
    computed_frame/3.               % +Frame, -Generic, -SlotValues

%!  computed_frame(+Frame, -Generic, -SlotValues) is semidet.
%
%   Hook: Frame is a computed instance of Generic with SlotValues, a list
%   of Slot=Value (several for the items of a multivalued slot).  Called
%   with Frame an atom that names no stored frame.

% The frame's kind, parents and values, stored or computed (deterministic
% for a known frame; enumerating only stored frames).
fkind(F, K) :-
    (   var(F) -> frame_(F, K)
    ;   frame_(F, K0) -> K = K0
    ;   atom(F), computed(F, _, _) -> K = instance
    ).

fisa(F, P) :-
    (   var(F) -> isa_(F, P)
    ;   frame_(F, _) -> isa_(F, P)
    ;   atom(F), computed(F, G, _) -> P = G
    ).

fvalue(F, S, V) :-
    (   frame_(F, _) -> value_(F, S, V)
    ;   atom(F), computed(F, _, SVs) -> member(S=V, SVs)
    ).

% What is read from frames is cached while the values generation (the
% journal watch `frame_values`) stays the same: the computed frames the
% hook gives (their values are a function of facts the hook's module
% never changes without frames_cache_reset/0), and the values of a slot
% (frame_values/3, but not those an if_needed procedure computes), these
% also while the latest stamp of the frame and its ancestors stays the
% same.  A change of one frame's own values gives it a new stamp
% (frame_changed/1): what is cached about it and the frames below it is
% unseen, what is cached about every other frame stays.  Training changes
% the frames of a type, step after step, and the frames it is asked about
% keep their cached values.  One recall reads its event's frame many
% times, and the shared frames of many.  Names that are no computed frame
% are kept too (most atoms looked at are values, not frames) until the
% hook's module says one is (frames_computed_new/1).  Each fact holds the
% generation it was read at, first hashed with what it is about (cache.pl):
% a lookup asks for the current generation's, so an older fact is never
% seen and a change of generation retracts nothing.  At most 300,000
% entries are kept; then the cache starts again.
:- dynamic
    computed_cache_/6,              % Key, Generation, Frame, Known, Generic, SlotValues
    values_cache_/5.                % Key, Generation, Frame, Slot, Values

computed(F, G, SVs) :-
    values_generation(Gen),
    cache_key(Gen, F, K),
    (   computed_cache_(K, Gen, F, Known, G0, SVs0)
    ->  Known == true, G = G0, SVs = SVs0
    ;   computed_frame(F, G0, SVs0)
    ->  cache_add(computed_cache_(K, Gen, F, true, G0, SVs0)),
        G = G0, SVs = SVs0
    ;   cache_add(computed_cache_(K, Gen, F, false, -, [])),
        fail
    ).

cache_clear :-
    retractall(computed_cache_(_, _, _, _, _, _)),
    retractall(values_cache_(_, _, _, _, _)).

cache_add(Fact) :-
    cache_add(frames_cache, 300000, cache_clear, Fact).

% a frame being made: nothing read from it while it was incomplete stays
% (values_cache_/5 holds values(Values), or no_slot for a slot the frame
% does not have)
forget_cached(F) :-
    retractall(values_cache_(_, _, F, _, _)).

%!  frames_computed_new(+Frame) is det.
%
%   The hook's module made Frame a computed frame (computed_frame/3 now
%   answers for it): what was cached about the name is dropped.

frames_computed_new(F) :-
    must_be(atom, F),
    retractall(computed_cache_(_, _, F, _, _, _)),
    retractall(values_cache_(_, _, F, _, _)).

%!  frames_generation(-Generation) is det.
%
%   A number that changes whenever a stored frame that existed changes (a
%   value put, set or removed, a parent added, a frame deleted or a
%   generic defined), the caches are reset (frames_cache_reset/0), or
%   every persistent fact may have changed (a journal reset or replayed):
%   the journal watch `frames_changes` (journal_watch/2), which other
%   watches may include.  Making a new instance frame does not change it
%   (unless its name is a stored value, or it is a subclass made by
%   frame_subclass/3): no frame's values, parents or matches change with
%   it.  What is computed from existing frames (matching.pl's memo) can
%   be kept while it stays the same.

frames_generation(G) :-
    journal_watch_generation(frames_changes, G).

% values_generation(-Generation): the generation of the values cache; it
% changes with frames_generation/1 except for a change of one frame's own
% values (frame_changed/1)
values_generation(G) :-
    journal_watch_generation(frame_values, G).

% frame_values_generation(+Frame, -Generation): the generation of what is
% cached of Frame's values: the values generation and the latest stamp of
% Frame and its ancestors (stamps are journal generations, so a change of
% any of them makes it new)
frame_values_generation(F, G-S) :-
    values_generation(G),
    cached_ancestors(F, As),
    foldl(later_stamp, [F|As], 0, S).

later_stamp(F, S0, S) :-
    (   stamp_(F, S1), S1 > S0 -> S = S1 ; S = S0 ).

% stamp_(Frame, N): Frame's own values changed, last at journal generation
% N.  Undone with a transaction that fails, as a value_/3 fact is: a
% stamp is never older than the facts.  New keys, not retracted facts,
% make the old values unseen (see cache.pl on retracting inside a
% transaction).
:- dynamic stamp_/2.

:- initialization(( journal_watch(frame_values, []),
                    journal_watch(frames_changes, [watch(frame_values)]) )).

% frames_changed: any frame's values may change
frames_changed :-
    journal_watch_touch(frame_values).

% frame_changed(+Frame): the own values of the stored Frame are about to
% change (or the frame to go).  What is computed from frames changes
% generation; of the values cache, only what Frame's and its
% descendants' values were.
frame_changed(F) :-
    journal_watch_touch(frames_changes),
    journal_generation(N),
    retractall(stamp_(F, _)),
    assertz(stamp_(F, N)).

must_be_stored(F) :-
    (   frame_(F, _)
    ->  true
    ;   fkind(F, _)
    ->  permission_error(modify, computed_frame, F)
    ;   existence_error(frame, F)
    ).

:- dynamic
    frame_/2,                       % Frame, Kind
    isa_/2,                         % Frame, Parent
    slot_def_/3,                    % Generic, Slot, Facets
    value_/3,                       % Frame, Slot, Value
    origin_/2,                      % Generic, Instance (createFrameSubclass)
    name_counter_/2.                % Generic, last N of Generic_N

% Not journaled: the ancestors of stored frames, as frame_ancestors/2
% computes them, filled on demand and dropped when an isa link changes.
:- dynamic ancestors_cache_/2.      % Frame, Ancestors

:- journal_persistent([ frames:frame_/2, frames:isa_/2, frames:slot_def_/3,
                        frames:value_/3, frames:origin_/2, frames:name_counter_/2 ]).

%!  frames_reset is det.
%
%   Remove every frame (and close any open journal).

frames_reset :-
    journal_reset,
    frames_cache_reset.

%!  frames_cache_reset is det.
%
%   Forget what is cached about the frames (their ancestors, computed
%   frames) and change frames_generation/1.  Needed only after frames
%   were changed behind the frame API's back: a journal replayed, the
%   facts of a computed frame removed.

frames_cache_reset :-
    retractall(ancestors_cache_(_, _)),
    retractall(stamp_(_, _)),
    cache_clear,
    frames_changed.

		 /*******************************
		 *           CREATING           *
		 *******************************/

%!  frame_define(+Name, +Parents, :SlotSpecs) is det.
%
%   Create the generic frame Name, a subclass of each generic frame in
%   Parents, declaring the slots in SlotSpecs.  A slot spec is `Slot` or
%   `Slot-Facets` (see the module documentation for facets).  Slots of the
%   parents are inherited and need not be declared again; declaring one
%   again overrides its facets.  The closures of `if_new` and `if_needed`
%   facets are called in the module that calls frame_define/3 unless they
%   are module-qualified.
%
%   @error permission_error(create, frame, Name) if Name exists.
%   @error existence_error(frame, P) if a parent does not exist.

frame_define(Name, Parents, M:SlotSpecs) :-
    must_be(atom, Name),
    must_be(list(atom), Parents),
    must_be(list, SlotSpecs),
    not_existing(Name),
    maplist(must_be_generic, Parents),
    maplist(slot_spec(M), SlotSpecs, Slots),
    duplicate_slots(Slots, Name),
    frames_changed,                 % a name that was a value is now a frame
    journal_transaction(
        ( journal_assert(frames:frame_(Name, generic)),
          forall(member(P, Parents), journal_assert(frames:isa_(Name, P))),
          forall(member(S-Fs, Slots),
                 journal_assert(frames:slot_def_(Name, S, Fs)))
        )).

not_existing(Name) :-
    (   fkind(Name, _)
    ->  permission_error(create, frame, Name)
    ;   true
    ).

slot_spec(M, Spec, Slot-Facets) :-
    (   Spec = Slot-Facets0
    ->  true
    ;   Slot = Spec, Facets0 = []
    ),
    must_be(atom, Slot),
    must_be(list, Facets0),
    maplist(check_facet, Facets0),
    maplist(qualify_facet(M), Facets0, Facets).

qualify_facet(M, if_new(C), if_new(Q)) :- !, qualify(M, C, Q).
qualify_facet(M, if_needed(C), if_needed(Q)) :- !, qualify(M, C, Q).
qualify_facet(_, F, F).

qualify(M, C, Q) :-
    (   C = _:_ -> Q = C ; Q = M:C ).

duplicate_slots(Slots, Frame) :-
    pairs_keys(Slots, Names),
    msort(Names, Sorted),
    (   append(_, [S, S|_], Sorted)
    ->  error_in(permission_error(declare, slot, S), "slot declared twice in frame ~w", [Frame])
    ;   true
    ).

check_facet(F) :-
    (   var(F)
    ->  instantiation_error(F)
    ;   facet(F)
    ->  true
    ;   domain_error(slot_facet, F)
    ).

facet(multivalued).
facet(type(T)) :- must_be(ground, T).
facet(one_of(L)) :- must_be(list, L), must_be(ground, L).
facet(default(V)) :- must_be(ground, V).
facet(if_new(C)) :- must_be(callable, C).
facet(if_needed(C)) :- must_be(callable, C).
facet(doc(D)) :- must_be(text, D).

must_be_frame(F) :-
    (   atom(F), fkind(F, _)
    ->  true
    ;   must_be(atom, F),
        existence_error(frame, F)
    ).

must_be_generic(F) :-
    must_be_frame(F),
    (   fkind(F, generic)
    ->  true
    ;   type_error(generic_frame, F)
    ).

must_be_instance(F) :-
    must_be_frame(F),
    (   fkind(F, instance)
    ->  true
    ;   type_error(instance_frame, F)
    ).

%!  frame_new(+Generic, ?Name, +SlotValues) is det.
%
%   Create the instance frame Name of Generic.  If Name is unbound a name
%   `Generic_N` is made.  SlotValues is a list of `Slot=Value`; for a
%   multivalued slot Value is the list of its items.  A value (or item) of
%   the form `new(G, SlotValues)` creates a nested instance of G, named
%   after Name and the slot.  Then every slot with an `if_new` procedure
%   and no value yet gets the value the procedure gives.

frame_new(Generic, Name, SlotValues) :-
    must_be_generic(Generic),
    must_be(list, SlotValues),
    journal_transaction(new_instance(Generic, Name, SlotValues)).

new_instance(Generic, Name, SlotValues) :-
    (   var(Name)
    ->  instance_name(Generic, Name)
    ;   must_be(atom, Name),
        not_existing(Name),
        (   value_(_, _, Name)
        ->  frames_changed          % a name that was a value is now a frame
        ;   true
        )
    ),
    journal_assert(frames:frame_(Name, instance)),
    journal_assert(frames:isa_(Name, Generic)),
    maplist(initial_value(Name), SlotValues),
    run_if_new(Name),
    forget_cached(Name).

initial_value(Frame, SV) :-
    (   SV = (Slot=Value)
    ->  true
    ;   type_error(slot_value_pair, SV)
    ),
    must_be(atom, Slot),
    slot_facets(Frame, Slot, Facets),
    (   memberchk(multivalued, Facets)
    ->  must_be(list, Value),
        foldl(add_item(Frame, Slot, Facets), Value, 1, _)
    ;   nested_value(Frame, Slot, 0, Value, V),
        put_value(Frame, Slot, Facets, V)
    ).

add_item(Frame, Slot, Facets, Item, K, K1) :-
    K1 is K + 1,
    nested_value(Frame, Slot, K, Item, V),
    put_value(Frame, Slot, Facets, V).

nested_value(Frame, Slot, K, Value, V) :-
    (   nonvar(Value), Value = new(G, SVs)
    ->  must_be_generic(G),
        must_be(list, SVs),
        (   K =:= 0
        ->  atomic_list_concat([Frame, Slot], '_', Base)
        ;   atomic_list_concat([Frame, Slot, K], '_', Base)
        ),
        fresh_name(Base, V),
        new_instance(G, V, SVs)
    ;   V = Value
    ).

run_if_new(Frame) :-
    frame_slot_names(Frame, Slots),
    forall(( member(S, Slots),
             slot_facets(Frame, S, Fs),
             memberchk(if_new(C), Fs),
             \+ value_(Frame, S, _) ),
           ( call(C, Frame, V)
           ->  put_checked(Frame, S, Fs, V)
           ;   true
           )).

% instance_name(+Generic, -Name): the next free Generic_N, from a counter
% kept with the frames (a search from 1 would make naming quadratic).
instance_name(Generic, Name) :-
    (   name_counter_(Generic, N0) -> true ; N0 = 0 ),
    next_free(Generic, N0, N, Name),
    (   name_counter_(Generic, N0)
    ->  journal_retract(frames:name_counter_(Generic, N0))
    ;   true
    ),
    journal_assert(frames:name_counter_(Generic, N)).

% A name that a computed frame has (every location_X is the location of
% room X, events.pl) is not free, nor are all the names after it: an
% instance of such a generic is named GenericN instead.
next_free(Generic, N0, N, Name) :-
    N1 is N0 + 1,
    atomic_list_concat([Generic, N1], '_', Name0),
    (   \+ frame_computed(Name0)
    ->  Name1 = Name0
    ;   atomic_list_concat([Generic, N1], Name1),
        \+ frame_computed(Name1)
    ->  true
    ;   domain_error(generic_whose_instance_names_are_computed, Generic)
    ),
    (   fkind(Name1, _)
    ->  next_free(Generic, N1, N, Name)
    ;   N = N1, Name = Name1
    ).

%!  fresh_name(+Base, -Name) is det.
%
%   Name is Base if no frame has that name, else the first free Base_N.

fresh_name(Base, Name) :-
    (   \+ fkind(Base, _)
    ->  Name = Base
    ;   between(2, inf, N),
        atomic_list_concat([Base, N], '_', Name),
        \+ fkind(Name, _)
    ->  true
    ).

%!  frame_add_parent(+Frame, +Parent) is det.
%
%   Add the generic frame Parent to the parents of Frame.
%
%   @error domain_error(acyclic_isa, Frame-Parent) if Parent is Frame or
%   one of its descendants.

frame_add_parent(Frame, Parent) :-
    must_be_stored(Frame),
    must_be_generic(Parent),
    (   ( Parent == Frame ; frame_isa(Parent, Frame) )
    ->  error_in(domain_error(acyclic_isa, Frame-Parent), "~w isa ~w would make a cycle", [Frame, Parent])
    ;   isa_(Frame, Parent)
    ->  true
    ;   journal_transaction(journal_assert(frames:isa_(Frame, Parent))),
        frames_cache_reset
    ).

%!  frame_delete(+Frame) is det.
%
%   Delete Frame and its slot values.
%
%   @error permission_error(delete, frame, Frame) if another frame has it
%   as a parent or refers to it in a slot.

frame_delete(Frame) :-
    must_be_stored(Frame),
    (   ( isa_(_, Frame) ; value_(_, _, Frame) )
    ->  permission_error(delete, frame, Frame)
    ;   frame_changed(Frame),
        journal_transaction(
            ( frame_kind(Frame, Kind),
              journal_retract(frames:frame_(Frame, Kind)),
              retractall(ancestors_cache_(Frame, _)),
              forall(isa_(Frame, P), journal_retract(frames:isa_(Frame, P))),
              forall(slot_def_(Frame, S, F), journal_retract(frames:slot_def_(Frame, S, F))),
              forall(value_(Frame, S, V), journal_retract(frames:value_(Frame, S, V))),
              forall(origin_(Frame, I), journal_retract(frames:origin_(Frame, I)))
            ))
    ).

		 /*******************************
		 *          STRUCTURE           *
		 *******************************/

%!  frame_exists(?Frame) is nondet.
%
%   True when Frame is a frame.

frame_exists(Frame) :-
    (   atom(Frame) -> fkind(Frame, _), ! ; frame_(Frame, _) ).

%!  frame_kind(?Frame, ?Kind) is nondet.
%
%   Kind is `generic` or `instance`.

frame_kind(Frame, Kind) :-
    (   atom(Frame) -> fkind(Frame, Kind0), !, Kind = Kind0 ; frame_(Frame, Kind) ).

%!  frame_computed(+Frame) is semidet.
%
%   Frame is a computed frame (computed_frame/3): stored nowhere.

frame_computed(Frame) :-
    atom(Frame),
    \+ frame_(Frame, _),
    computed(Frame, _, _).

%!  frame_parents(+Frame, -Parents) is det.
%
%   Parents are the frames Frame isa directly, in the order they were given.

frame_parents(Frame, Parents) :-
    must_be_frame(Frame),
    findall(P, fisa(Frame, P), Parents).

%!  frame_ancestors(+Frame, -Ancestors) is det.
%
%   Ancestors are all frames above Frame, nearest first: depth first,
%   parents in order, each once.  This is the order of inheritance.

frame_ancestors(Frame, Ancestors) :-
    must_be_frame(Frame),
    cached_ancestors(Frame, Ancestors).

% A computed frame's ancestors are its generic's and the generic: computed
% frames are not cached (there may be millions).
cached_ancestors(F, As) :-
    (   ancestors_cache_(F, As0)
    ->  As = As0
    ;   frame_(F, _)
    ->  ancestors([F], [F], Rev),
        reverse(Rev, [F|As]),
        assertz(ancestors_cache_(F, As))
    ;   fisa(F, G)
    ->  cached_ancestors(G, GAs),
        As = [G|GAs]
    ;   As = []
    ).

ancestors([], Seen, Seen).
ancestors([F|Fs], Seen0, Seen) :-
    findall(P, ( fisa(F, P), \+ memberchk(P, Seen0) ), Ps0),
    list_to_set(Ps0, Ps),
    foldl(visit, Ps, Seen0, Seen1),
    ancestors(Fs, Seen1, Seen).

visit(P, Seen0, Seen) :-
    (   memberchk(P, Seen0)
    ->  Seen = Seen0
    ;   ancestors([P], [P|Seen0], Seen)
    ).

%!  frame_isa(+Frame, +Ancestor) is semidet.
%
%   True when Ancestor is Frame or above it.

frame_isa(Frame, Frame) :-
    !.
frame_isa(Frame, Ancestor) :-
    fisa(Frame, P),
    frame_isa(P, Ancestor),
    !.

%!  frame_children(+Generic, -Children) is det.
%
%   Children are the generic frames that have Generic as a parent.

frame_children(G, Children) :-
    must_be_frame(G),
    findall(C, ( isa_(C, G), frame_(C, generic) ), Children).

%!  frame_instances(+Generic, -Instances) is det.
%
%   Instances are the instance frames made directly from Generic.

frame_instances(G, Instances) :-
    must_be_frame(G),
    findall(I, ( isa_(I, G), frame_(I, instance) ), Instances).

%!  frame_origin(?Generic, ?Instance) is nondet.
%
%   Generic was made from Instance by frame_subclass/3.

frame_origin(G, I) :-
    origin_(G, I).

%!  frame_slot(+Frame, ?Slot, -Facets) is nondet.
%
%   Slot is declared for Frame (by it or an ancestor) with Facets; the
%   nearest declaration counts.

frame_slot(Frame, Slot, Facets) :-
    frame_slot_names(Frame, Slots),
    member(Slot, Slots),
    slot_facets(Frame, Slot, Facets).

%!  frame_slot_names(+Frame, -Slots) is det.
%
%   Slots are the names of all slots of Frame, those of the most general
%   ancestors first, each once.

frame_slot_names(Frame, Slots) :-
    frame_ancestors(Frame, As),
    reverse([Frame|As], Order),
    findall(S, ( member(F, Order), slot_def_(F, S, _) ), Ss),
    list_to_set(Ss, Slots).

slot_facets(Frame, Slot, Facets) :-
    must_be_frame(Frame),
    (   slot_def(Frame, Slot, Facets)
    ->  true
    ;   error_in(existence_error(slot, Slot), "in frame ~w", [Frame])
    ).

% slot_def(+Frame, +Slot, -Facets): the nearest declaration of Slot
slot_def(Frame, Slot, Facets) :-
    (   slot_def_(Frame, Slot, Facets)
    ->  true
    ;   frame_ancestors(Frame, As),
        member(A, As),
        slot_def_(A, Slot, Facets)
    ->  true
    ).

%!  slot_multivalued(+Frame, +Slot) is semidet.
%
%   True when Slot of Frame is multivalued.

slot_multivalued(Frame, Slot) :-
    slot_facets(Frame, Slot, Facets),
    memberchk(multivalued, Facets).

		 /*******************************
		 *            VALUES            *
		 *******************************/

%!  frame_put(+Frame, +Slot, +Value) is det.
%
%   Store Value in Slot of Frame: it replaces the value of a single-valued
%   slot and is added (once) to the items of a multivalued one.
%
%   @error instantiation_error if Value is not ground.
%   @error existence_error(slot, Slot) if Frame has no such slot.

frame_put(Frame, Slot, Value) :-
    must_be(atom, Slot),
    slot_facets(Frame, Slot, Facets),
    must_be_stored(Frame),
    must_be(ground, Value),
    (   value_(Frame, Slot, Value),
        ( memberchk(multivalued, Facets) -> true ; \+ ( value_(Frame, Slot, V), V \== Value ) )
    ->  true                        % nothing changes
    ;   frame_changed(Frame),
        journal_transaction(put_value(Frame, Slot, Facets, Value))
    ).

put_value(Frame, Slot, Facets, Value) :-
    check_value(Frame, Slot, Facets, Value),
    put_checked(Frame, Slot, Facets, Value).

put_checked(Frame, Slot, Facets, Value) :-
    (   memberchk(multivalued, Facets)
    ->  (   value_(Frame, Slot, Value)
        ->  true
        ;   journal_assert(frames:value_(Frame, Slot, Value))
        )
    ;   forall(value_(Frame, Slot, Old),
               journal_retract(frames:value_(Frame, Slot, Old))),
        journal_assert(frames:value_(Frame, Slot, Value))
    ).

%!  frame_set(+Frame, +Slot, +Values) is det.
%
%   Replace all own values of Slot: Values is a list of items for a
%   multivalued slot, a list of one value (or []) for a single-valued one.

frame_set(Frame, Slot, Values) :-
    must_be(atom, Slot),
    must_be(list, Values),
    slot_facets(Frame, Slot, Facets),
    must_be_stored(Frame),
    (   \+ memberchk(multivalued, Facets), Values = [_,_|_]
    ->  type_error(single_value_list, Values)
    ;   true
    ),
    maplist(check_value(Frame, Slot, Facets), Values),
    own_values(Frame, Slot, Old),
    (   Old == Values
    ->  true                        % nothing changes
    ;   frame_changed(Frame),
        set_values(Frame, Slot, Facets, Values)
    ).

set_values(Frame, Slot, Facets, Values) :-
    journal_transaction(
        ( forall(value_(Frame, Slot, Old),
                 journal_retract(frames:value_(Frame, Slot, Old))),
          forall(member(V, Values), put_checked(Frame, Slot, Facets, V))
        )).

%!  frame_remove(+Frame, +Slot, +Value) is det.
%
%   Remove Value from the own values of Slot, if it is there.

frame_remove(Frame, Slot, Value) :-
    must_be(atom, Slot),
    slot_facets(Frame, Slot, _),
    must_be_stored(Frame),
    (   value_(Frame, Slot, Value)
    ->  frame_changed(Frame),
        journal_transaction(journal_retract(frames:value_(Frame, Slot, Value)))
    ;   true
    ).

check_value(Frame, Slot, Facets, Value) :-
    must_be(ground, Value),
    (   memberchk(type(T), Facets)
    ->  check_type(T, Frame, Slot, Value)
    ;   true
    ),
    (   memberchk(one_of(L), Facets)
    ->  must_be_in(oneof(L), Value)
    ;   true
    ).

check_type(frame, _, _, V) :-
    !,
    must_be_frame(V).
check_type(T, Frame, Slot, V) :-
    fkind(T, _),
    !,
    must_be_frame(V),
    (   frame_isa(V, T)
    ->  true
    ;   error_in(type_error(T, V), "slot ~w of ~w holds ~w frames", [Slot, Frame, T])
    ).
check_type(T, _, _, V) :-
    (   clause(error:has_type(T, _), _)
    ->  must_be_in(T, V)
    ;   existence_error(frame, T)
    ).

%!  frame_get(+Frame, +Slot, -Value) is nondet.
%
%   Value is the value of Slot (single-valued: at most one solution) or one
%   of its items (multivalued), own, inherited, needed or default.

frame_get(Frame, Slot, Value) :-
    frame_values(Frame, Slot, Values),
    member(Value, Values).

%!  frame_values(+Frame, +Slot, -Values) is det.
%
%   Values is the list of items of Slot, or the one value of a
%   single-valued slot in a list, or [] when it has none.

frame_values(Frame, Slot, Values) :-
    (   cached_values(Frame, Slot, Values0)
    ->  (   Values0 = values(Vs)
        ->  Values = Vs
        ;   error_in(existence_error(slot, Slot), "in frame ~w", [Frame])
        )
    ;   slot_facets(Frame, Slot, Facets),
        resolve_and_cache(Frame, Slot, Facets, Values)
    ).

%!  frame_slot_values(+Frame, +Slot, -Values) is det.
%
%   As frame_values/3, but Values is [] when Frame has no slot Slot (no
%   error: a matcher asks every frame for slots that few have).

frame_slot_values(Frame, Slot, Values) :-
    (   cached_values(Frame, Slot, Values0)
    ->  (   Values0 = values(Vs) -> Values = Vs ; Values = [] )
    ;   must_be_frame(Frame),
        (   slot_def(Frame, Slot, Facets)
        ->  resolve_and_cache(Frame, Slot, Facets, Values)
        ;   frame_values_generation(Frame, Gen),
            cache_values(Gen, Frame, Slot, no_slot),
            Values = []
        )
    ).

% cached_values(+Frame, +Slot, -Cached): values(Values) or no_slot
cached_values(Frame, Slot, Cached) :-
    (   atom(Slot) -> true ; must_be(atom, Slot) ),
    frame_values_generation(Frame, Gen),
    cache_key(Gen, Frame-Slot, K),
    values_cache_(K, Gen, Frame, Slot, Cached).

% cache_values(+Generation, +Frame, +Slot, +Cached): Generation is taken
% before the values are read, so a fact is never newer than what it was
% read from
cache_values(Gen, Frame, Slot, Cached) :-
    cache_key(Gen, Frame-Slot, K),
    cache_add(values_cache_(K, Gen, Frame, Slot, Cached)).

resolve_and_cache(Frame, Slot, Facets, Values) :-
    frame_values_generation(Frame, Gen),
    resolve(Frame, Slot, Facets, Values, Source),
    (   Source == if_needed
    ->  volatile_read
    ;   cache_values(Gen, Frame, Slot, values(Values))
    ).

%!  frames_volatile_reads(-Count) is det.
%
%   How many reads of slot values (in this thread) an if_needed procedure
%   answered: such values may change with facts no generation covers, so
%   what is computed from them must not be cached.  A caller compares the
%   count before and after a computation.

frames_volatile_reads(N) :-
    (   nb_current(frames_volatile_reads, N0) -> N = N0 ; N = 0 ).

volatile_read :-
    frames_volatile_reads(N0),
    N is N0 + 1,
    nb_setval(frames_volatile_reads, N).

resolve(Frame, Slot, Facets, Values, Source) :-
    (   own_values(Frame, Slot, Vs), Vs \== []
    ->  Values = Vs, Source = own
    ;   frame_ancestors(Frame, As),
        member(A, As),
        own_values(A, Slot, Vs), Vs \== []
    ->  Values = Vs, Source = inherited(A)
    ;   memberchk(if_needed(C), Facets)
    ->  Source = if_needed,
        (   memberchk(multivalued, Facets)
        ->  findall(V, call(C, Frame, V), Values)
        ;   call(C, Frame, V)
        ->  Values = [V]
        ;   Values = []
        )
    ;   memberchk(default(D), Facets)
    ->  Source = default,
        (   memberchk(multivalued, Facets) -> Values = D ; Values = [D] )
    ;   Values = [], Source = none
    ).

own_values(Frame, Slot, Values) :-
    findall(V, fvalue(Frame, Slot, V), Values).

%!  frame_own_values(+Frame, ?Slot, -Values) is nondet.
%
%   Values (non-empty) are the values stored in Frame itself for Slot.

frame_own_values(Frame, Slot, Values) :-
    must_be_frame(Frame),
    (   atom(Slot)
    ->  own_values(Frame, Slot, Values), Values \== []
    ;   findall(S, fvalue(Frame, S, _), Ss0),
        list_to_set(Ss0, Ss),
        member(Slot, Ss),
        own_values(Frame, Slot, Values)
    ).

%!  frame_describe(+Frame, -Description) is det.
%
%   Description is frame(Name, Kind, Parents, Slots), Slots a list of
%   slot(Name, Multivalued, DeclaredIn, Facets, Values, Source) for every
%   slot of Frame: Multivalued is true or false; Source is `own`,
%   `inherited(Frame)`, `default`, `if_needed` (not run) or `none`.

frame_describe(Frame, frame(Frame, Kind, Parents, Slots)) :-
    must_be_frame(Frame),
    fkind(Frame, Kind),
    frame_parents(Frame, Parents),
    frame_slot_names(Frame, Names),
    maplist(describe_slot(Frame), Names, Slots).

describe_slot(Frame, Slot, slot(Slot, Multi, DeclaredIn, Facets, Values, Source)) :-
    frame_ancestors(Frame, As),
    once(( member(DeclaredIn, [Frame|As]), slot_def_(DeclaredIn, Slot, Facets) )),
    (   memberchk(multivalued, Facets) -> Multi = true ; Multi = false ),
    (   select(if_needed(_), Facets, Rest)
    ->  resolve(Frame, Slot, Rest, Values0, Source0),
        (   Source0 == none -> Values = [], Source = if_needed
        ;   Source0 == default -> Values = [], Source = if_needed
        ;   Values = Values0, Source = Source0
        )
    ;   resolve(Frame, Slot, Facets, Values, Source)
    ).

%   must_be_in(+Type, +Value): as must_be/2, but a value of the right kind
%   outside the allowed range or set is an ISO domain error.

must_be_in(Type, V) :-
    (   is_of_type(Type, V)
    ->  true
    ;   Type = oneof(_)
    ->  domain_error(Type, V)
    ;   Type = between(L, _), integer(L), integer(V)
    ->  domain_error(Type, V)
    ;   Type = between(L, _), number(L), number(V)
    ->  domain_error(Type, V)
    ;   must_be(Type, V)
    ).

%   error_in(+Formal, +Format, +Args): throw Formal with a message that
%   says where it happened.

error_in(Formal, Format, Args) :-
    format(string(Message), Format, Args),
    throw(error(Formal, context(_, Message))).

		 /*******************************
		 *   ALGORITHM 14: SUBCLASSES   *
		 *******************************/

%!  frame_subclass(+Instance, ?Name, -Generic) is det.
%
%   createFrameSubclass (algorithm 14): make a new generic frame Generic,
%   a subclass of the parents of Instance, whose slot values are those of
%   Instance; where a value is itself an instance frame, it is replaced by a
%   new subclass made from it in the same way, named after Generic and the
%   slot.  Generic is Name when given and free, else a fresh name built from
%   Name (or from the parent when Name is unbound).  Each new generic frame
%   records the instance it came from (frame_origin/2).

frame_subclass(Instance, Name, Generic) :-
    must_be_instance(Instance),
    (   var(Name)
    ->  frame_parents(Instance, [P|_]),
        Base = P
    ;   must_be(atom, Name),
        Base = Name
    ),
    frames_changed,                 % its name may be one a value had
    journal_transaction(subclass(Instance, Base, Generic, [])).

% Path: the Instance-Generic pairs above this frame.  A frame met again on
% its own path (a cycle) is its generic copy; a frame referred to from two
% slots (one time frame as start and end) gets a copy in each, so that
% generalising one leaves the other alone.
subclass(I, Base, G, Path) :-
    (   memberchk(I-G0, Path)
    ->  G = G0
    ;   fresh_name(Base, G),
        journal_assert(frames:frame_(G, generic)),
        forall(fisa(I, P), journal_assert(frames:isa_(G, P))),
        journal_assert(frames:origin_(G, I)),
        findall(S-Vs, frame_own_values(I, S, Vs), SVs),
        forall(member(SV, SVs), subclass_slot(I, G, [I-G|Path], SV)),
        forget_cached(G)
    ).

subclass_slot(I, G, Path, S-Vs) :-
    slot_facets(I, S, Facets),
    (   memberchk(multivalued, Facets)
    ->  foldl(subclass_item(G, S, Facets, multi, Path), Vs, 1, _)
    ;   Vs = [V],
        subclass_item(G, S, Facets, single, Path, V, 1, _)
    ).

subclass_item(G, S, Facets, Arity, Path, V, K, K1) :-
    K1 is K + 1,
    (   atom(V), fkind(V, instance), frame_typed(Facets)
    ->  (   Arity == multi
        ->  atomic_list_concat([G, S, K], '_', Base)
        ;   atomic_list_concat([G, S], '_', Base)
        ),
        subclass(V, Base, GV, Path),
        put_checked(G, S, Facets, GV)
    ;   put_checked(G, S, Facets, V)
    ).

frame_typed(Facets) :-
    memberchk(type(T), Facets),
    (   T == frame
    ->  true
    ;   frame_(T, _)
    ).

		 /*******************************
		 *      SLOT SEMANTICS (4.3.1)  *
		 *******************************/

%!  values_match(+Multivalued, +Values1, +Values2) is semidet.
%
%   The values of one slot in two frames match, with the thesis's
%   semantics: the items of a multivalued slot are alternatives, so they
%   match when they share an item; a single-valued slot matches when both
%   hold the same value, where a list held as the value is a conjunction
%   that matches a list with the same members in any order.  Values are as
%   given by frame_values/3; an empty slot matches only an empty slot.

values_match(true, Vs1, Vs2) :-
    !,
    (   Vs1 == [], Vs2 == []
    ->  true
    ;   member(V, Vs1), memberchk(V, Vs2)
    ->  true
    ).
values_match(false, Vs1, Vs2) :-
    (   Vs1 = [V1], Vs2 = [V2]
    ->  same_value(V1, V2)
    ;   Vs1 == [], Vs2 == []
    ).

same_value(V1, V2) :-
    (   is_list(V1), is_list(V2)
    ->  msort(V1, S), msort(V2, S)
    ;   V1 == V2
    ).
