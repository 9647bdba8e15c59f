:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(episodic).

fresh :- kb_open_memory([]).

pred(Name, Args, Neg, new(predicate, [name=Name, arity=N, arguments=Args, negated=Neg])) :-
    length(Args, N).

% object frames are named o_Id, as the memory names them
obj(Id, Class) :- atom_concat(o_, Id, F), frame_new(object, F, [name=Id, class=Class]).

:- begin_tests(episodic).

% T3: the default policies of 4.4.1.
test(default_policies, [setup(fresh), cleanup(kb_close)]) :-
    rdr_rule(event, _, 1, [match(action)], match),
    rdr_rule(object, _, 1, [match(class)], match),
    \+ rdr_rule(time, _, 1, _, match).

test(event_matches_by_action_and_not_by_time, [setup(fresh), cleanup(kb_close)]) :-
    obj(g1, glass), obj(g2, glass), obj(fl, floor),
    pred(on, [o_g1, o_fl], false, E1), pred(on, [o_g1, o_fl], true, P1),
    pred(on, [o_g2, o_fl], false, E2), pred(on, [o_g2, o_fl], true, P2),
    frame_new(event, a, [action=new(action, [preconditions=[P1], effects=[E1]]),
                          end_time=new(time, [hour=9])]),
    frame_new(event, b, [action=new(action, [preconditions=[P2], effects=[E2]]),
                          end_time=new(time, [hour=9])]),
    frames_match(a, b, match, _),
    frames_match(a_end_time, b_end_time, no_match, _).

% A class matches its subclasses (isa-aware).
test(class_matches_subclass, [setup(fresh), cleanup(kb_close)]) :-
    world:assertz(subclass_(apple, fruit)),
    frame_new(object, gen, [class=fruit]),
    obj(a1, apple), obj(c1, cup),
    frames_match(gen, o_a1, match, _),
    frames_match(gen, o_c1, no_match, _).

% T10: frame intersection keeps what is shared; nested frames too.
test(intersection_keeps_what_is_shared, [setup(fresh), cleanup(kb_close)]) :-
    frame_new(event, e1, [end_time=new(time, [hour=8, weekday=monday]),
                          end_location=new(location, [room_name=hall])]),
    frame_subclass(e1, visit, G),
    frame_new(event, e2, [end_time=new(time, [hour=9, weekday=monday]),
                          end_location=new(location, [room_name=hall])]),
    frame_intersection(G, e2),
    frame_get(G, end_time, T),
    frame_values(T, hour, []),
    frame_values(T, weekday, [monday]),
    frame_get(G, end_location, L),
    frame_values(L, room_name, [hall]),
    induce_policy(G, e2),
    rdr_rule(T, _, 1, Conds, match),
    Conds == [match(weekday)],
    % inducing again with the same case adds no rule
    aggregate_all(count, rdr_rule(T, _, _, _, _), N0),
    induce_policy(G, e2),
    aggregate_all(count, rdr_rule(T, _, _, _, _), N0).

% T5: items of multivalued slots are paired by parent and name.
test(multivalued_items_pair_by_kind, [setup(fresh), cleanup(kb_close)]) :-
    obj(dog1, dog), obj(cat1, cat), obj(dog2, dog),
    pred(here, [o_dog1], false, P1), pred(here, [o_cat1], false, P2), pred(here, [o_dog2], false, P3),
    frame_new(action, a1, [effects=[P1, P2]]),
    frame_subclass(a1, seen, G),
    frame_new(action, a2, [effects=[P3]]),
    frame_intersection(G, a2),
    frame_values(G, effects, [Kept]),
    frame_get(Kept, arguments, [Arg]),
    frame_get(Arg, class, dog).

:- end_tests(episodic).
