:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(episodic).
:- use_module(trainer).

% An event: an object falls; a time; a place.
fall(Name, Obj, Class, Time, Room, E) :-
    frame_new(object, Obj, [name=Name, class=Class]),
    Time = time(Y, Mo, D, WD, H, Mi, P),
    frame_new(event, E,
              [ action=new(action, [effects=[new(predicate, [name=falls, arity=1, arguments=[Obj],
                                                             negated=false])]]),
                end_time=new(time, [year=Y, month=Mo, day=D, weekday=WD, hour=H, minute=Mi,
                                    part_of_day=P]),
                end_location=new(location, [room_name=Room])
              ]).

% Figure 5.1: the first observation becomes the type glass_falls, whose
% frames get the "template" rules of 5.2.1.1: every slot must match.
glass_type :-
    kb_open_memory([]),
    fall(glass_one, ob1, glass, time(2019, 12, 14, saturday, 10, 30, morning), kitchen, E1),
    frame_subclass(E1, glass_falls, G),
    frame_get(G, action, A), frame_get(A, effects, P),
    frame_subclass(ob1, glass_object, OG),
    frame_set(P, arguments, [[OG]]),
    template(G, [match(action), match(end_time), match(end_location)]),
    template(OG, [match(name), match(class)]),
    frame_get(G, end_time, T),
    template(T, [match(year), match(month), match(day), match(weekday), match(hour),
                 match(minute), match(part_of_day)]),
    frame_get(G, end_location, L),
    template(L, [match(room_name)]).

template(F, Conds) :-
    rdr_new(F, no_match, template),
    rdr_add(F, 1, Conds, match, template, _).

% Figure 5.2: glass_two, a different time in every slot, another place.
obs2(E) :- fall(glass_two, ob2, glass, time(2020, 3, 2, monday, 17, 5, evening), lounge, E).
obs3(E) :- fall(glass_three, ob3, glass, time(2021, 7, 9, friday, 21, 45, night), office, E).
cup(E) :- fall(cup_one, ob4, cup, time(2019, 12, 14, saturday, 10, 30, morning), kitchen, E).

trainer_yes(same(_, _), yes).
trainer_yes(relevant(_, _, _), yes).       % every difference may be ignored

:- begin_tests(trainer).

test(second_glass_is_missed_by_the_template, [setup(glass_type), cleanup(kb_close), K == no_match]) :-
    obs2(E), frames_match(glass_falls, E, K, _).

test(training_asks_eleven_questions_and_learns_the_action, [setup(glass_type), cleanup(kb_close)]) :-
    obs2(E),
    train_manual(glass_falls, E, trainer_yes, Qs),
    % the thesis counts 12 with an 8-slot time frame: 1 (object name)
    % + 8 (time) + 1 (place) + 2 (the event's time and place); ours has 7
    length(Qs, 11),
    Qs = [relevant(glass_object, name, false)|_],
    findall(S, member(relevant(_, S, _), Qs), Slots),
    subtract(Slots, [name, end_time, end_location, room_name], TimeSlots),
    length(TimeSlots, 7),
    frames_match(glass_falls, E, match, _),
    rdr_rule(glass_falls, _, 1, [match(action)], match),
    rdr_rule(glass_object, _, 1, [match(class)], match),
    obs3(E3), frames_match(glass_falls, E3, match, _),
    cup(C), frames_match(glass_falls, C, no_match, _).

% 5.2.3: meetings.  Action m (a meeting), time, place.
meeting(Act, WD, Room, E) :-
    frame_new(event, E,
              [ action=new(action, [preconditions=[new(predicate, [name=Act, arity=0, arguments=[],
                                                                   negated=true])],
                                    effects=[new(predicate, [name=Act, arity=0, arguments=[],
                                                             negated=false])]]),
                end_time=new(time, [weekday=WD, hour=10]),
                end_location=new(location, [room_name=Room])
              ]).

meeting_type(Conds) :-
    kb_open_memory([]),
    meeting(meets, monday, room_a, E1),
    frame_subclass(E1, meeting, G),
    rdr_new(G, no_match, induced),
    rdr_add(G, 1, Conds, match, E1, _),
    frame_get(G, end_time, T),
    rdr_new(T, no_match, induced),
    rdr_add(T, 1, [match(weekday), match(hour)], match, induced, _).

case_a :- meeting_type([match(action), match(end_time)]).
case_b :- meeting_type([match(action), match(end_time), match(end_location)]).

trainer_a(same(_, _), no).                 % the room is booked: another meeting
trainer_a(relevant(_, end_location, true), yes).
trainer_a(confirm(_, _), yes).             % the first meeting's room is booked too

trainer_b(same(_, _), yes).                % the same meeting in another room
trainer_b(relevant(_, end_location, false), yes).   % the room may be ignored


test(case_a_exception_on_location, [setup(case_a), cleanup(kb_close)]) :-
    meeting(meets, monday, room_a, O),
    frames_match(meeting, O, match, _),
    train_manual(meeting, O, trainer_a, Qs),
    Qs = [relevant(meeting, end_location, true), confirm(rule(meeting, _), [_])],
    rdr_children(meeting, 2, [X]),
    rdr_rule(meeting, X, 2, [match(end_location)], no_match),
    meeting(meets, monday, room_a, O1), frames_match(meeting, O1, no_match, _),
    meeting(meets, monday, room_b, O2), frames_match(meeting, O2, match, _),
    meeting(lunch, monday, room_a, O3), frames_match(meeting, O3, no_match, _).

test(case_b_alternative_without_location, [setup(case_b), cleanup(kb_close)]) :-
    meeting(meets, monday, room_b, O),
    frames_match(meeting, O, no_match, _),
    train_manual(meeting, O, trainer_b, Qs),
    % bottom up, as in the glass example: the room of the location frame,
    % then the location slot of the meeting
    Qs == [relevant(meeting_end_location, room_name, false),
           relevant(meeting, end_location, false)],
    rdr_children(meeting, 1, [_, Alt]),
    rdr_rule(meeting, Alt, 1, Conds, match),
    msort(Conds, [match(action), match(end_time)]),
    meeting(meets, monday, room_a, O1), frames_match(meeting, O1, match, _),
    meeting(meets, monday, room_c, O2), frames_match(meeting, O2, match, _),
    meeting(lunch, monday, room_a, O3), frames_match(meeting, O3, no_match, _).

% A rule that would change what a stored cornerstone case concludes needs
% the trainer's confirmation.
trainer_refuses(same(_, _), no).
trainer_refuses(relevant(_, end_location, true), yes).
trainer_refuses(confirm(_, _), no).

test(cornerstone_change_needs_confirmation, [setup(case_a), cleanup(kb_close)]) :-
    % the meeting made the type; it is the cornerstone of the match rule
    rdr_cornerstone(meeting, 2, M1),
    meeting(meets, monday, room_a, O),
    train_manual(meeting, O, trainer_refuses, Qs),
    Qs = [relevant(meeting, end_location, true), confirm(rule(meeting, _), [M1])],
    \+ rdr_children(meeting, 2, [_|_]),
    frames_match(meeting, M1, match, _).

test(bad_answer, [setup(case_a), cleanup(kb_close), error(domain_error(yes_or_no, maybe))]) :-
    meeting(meets, monday, room_a, O),
    train_manual(meeting, O, [_, maybe]>>true, _).

:- end_tests(trainer).
