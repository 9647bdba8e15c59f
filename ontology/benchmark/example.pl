% A small benchmark in the format of prolog/synth.pl: three event types of
% a household robot, each a generic frame with the values of a first
% observation, a hand-crafted recall policy (thesis 6.2.2.1) and the legal
% values of its slots (6.2.2.2).  Read term by term, never consulted.
%
%   frame(Name, Parent, [Slot = Value, ...]).   a generic frame
%   policy(Name, if(Conditions, Conclusion, Exceptions)).
%   legal(Frame, Slot, one_of(Values) | between(Low, High)).
%   event_type(Name).
%   sequence(Name, [EventType, ...]).          a sequence type, in order
%
% A frame without a policy uses the one it inherits (an object: match its
% class; a predicate: name, arity, arguments and sign).  Legal values given
% for a core frame (time, location) hold for every frame below it.

% -- legal values shared by every type ------------------------------------

legal(time, weekday, one_of([monday, tuesday, wednesday, thursday, friday, saturday, sunday])).
legal(time, part_of_day, one_of([morning, afternoon, evening, night])).
legal(time, hour, between(0, 23)).
legal(location, room_name, one_of([kitchen, hallway, living_room, dining_room, bedroom])).

% -- a glass breaks: only what happened matters ----------------------------

frame(o_glass, object, [name=glass_1, class=glass]).
legal(o_glass, name, one_of([glass_1, glass_2, glass_3])).
frame(o_floor, object, [name=floor, class=floor]).
frame(o_table, object, [name=table, class=table]).
frame(p_glass_on_table, predicate, [name=on, arity=2, arguments=[o_glass, o_table], negated=false]).
frame(p_glass_on_floor, predicate, [name=on, arity=2, arguments=[o_glass, o_floor], negated=false]).
frame(p_glass_broken, predicate, [name=broken, arity=1, arguments=[o_glass], negated=false]).
frame(a_glass_breaks, action, [name=breaks, preconditions=[p_glass_on_table],
                               effects=[p_glass_on_floor, p_glass_broken]]).
frame(t_glass_breaks, time, [weekday=tuesday, part_of_day=afternoon, hour=15]).
policy(t_glass_breaks, if([], no_match, [])).
frame(l_glass_breaks, location, [room_name=kitchen]).
frame(glass_breaks, event, [action=a_glass_breaks, end_time=t_glass_breaks,
                            end_location=l_glass_breaks]).
policy(glass_breaks, if([], no_match, [if([match(action)], match, [])])).
event_type(glass_breaks).

% -- Jack visits: on Monday mornings, or on Friday evenings ----------------

frame(o_jack, object, [name=jack, class=friend]).
policy(o_jack, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_jack, name, one_of([jack, mia, noah])).
frame(p_jack_at_house, predicate, [name=at_house, arity=1, arguments=[o_jack], negated=false]).
frame(p_jack_away, predicate, [name=at_house, arity=1, arguments=[o_jack], negated=true]).
frame(a_jack_arrives, action, [name=arrives, preconditions=[p_jack_away],
                               effects=[p_jack_at_house]]).
frame(l_hallway, location, [room_name=hallway]).

frame(t_monday_morning, time, [weekday=monday, part_of_day=morning, hour=9]).
policy(t_monday_morning, if([], no_match, [if([match(weekday), match(part_of_day)], match, [])])).
frame(jack_visits_monday_morning, event, [action=a_jack_arrives, end_time=t_monday_morning,
                                          end_location=l_hallway]).
policy(jack_visits_monday_morning,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(jack_visits_monday_morning).

% Friday evenings, or seven in the evening on any day: two rules that
% conclude match, the second with an exception
frame(t_friday_evening, time, [weekday=friday, part_of_day=evening, hour=19]).
policy(t_friday_evening,
       if([], no_match, [ if([match(weekday), match(part_of_day)], match, []),
                          if([match(hour)], match,
                             [if([mismatch(part_of_day)], no_match, [])]) ])).
frame(jack_visits_friday_evening, event, [action=a_jack_arrives, end_time=t_friday_evening,
                                          end_location=l_hallway]).
policy(jack_visits_friday_evening,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(jack_visits_friday_evening).

% -- the sequence types: here each one event long (ESL 1) -----------------

sequence(glass_accident, [glass_breaks]).
sequence(jack_on_monday, [jack_visits_monday_morning]).
sequence(jack_on_friday, [jack_visits_friday_evening]).
