% A household-robot benchmark in the format of prolog/synth.pl, shaped as
% the thesis's data set (section 6.2, table 6.1): 40 event types, each a
% generic frame below `event` with the values of a first observation, a
% hand-crafted recall policy (6.2.2.1) and the legal values of its slots
% (6.2.2.2), grouped into 27 sequence types:
%
%   ESL   1  2  3  4  5  6  7  8  9
%   seqs  7  7  4  2  2  2  1  1  1      (87 positions for 40 types)
%
% Read term by term, never consulted:
%
%   frame(Name, Parent, [Slot = Value, ...]).   a generic frame
%   policy(Name, if(Conditions, Conclusion, Exceptions)).
%   legal(Frame, Slot, one_of(Values) | between(Low, High)).
%   event_type(Name).
%   sequence(Name, [Type1, Type2, ...]).   a sequence type, its types in order
%
% Sequences.  An event at position k > 1 of a sequence has, in its
% connected_events, a connected_event frame whose event is the type at
% position k - 1 and whose temporal_relation is met_by (it follows at once)
% or preceded_by.  A type shared by several sequences lists one connected
% event for each type that comes before it in one of them (the items of a
% multivalued slot are alternatives), so the connected events of the file
% form an acyclic graph of which every sequence is a path.  Each sequence
% is a comment, one line each, of the form
%
%   %% sequence NAME: [Type1, Type2, ...]
%
% followed by the same as a term, sequence(NAME, [Type1, Type2, ...]), and
% placed above the types it introduces (a type is defined in the first
% sequence it occurs in; later sequences only name it).
%
% What is matched.  Every event policy matches its action (an action on
% preconditions AND effects, by default; a predicate on name, arity,
% arguments and sign; an object on its class, a person also on the name).
% Some also match end_time (whose time frame then has a policy of its
% own: a time never matches by default), end_location (a location frame
% l_ROOM, with the default policy: the room) or connected_events.
%
% The synthesiser builds a nested frame from the frame's own policy
% whatever the event's rule tests, so a location the event does not test
% is one of the la_ROOM frames, whose policy never concludes match: its
% room is then drawn from the legal rooms.  Times the event does not test
% have no policy (the default never matches) for the same reason.
%
% Frame names: o_ objects, p_ predicates, a_ actions, t_ times, l_ and la_
% locations, tr_ temporal relations, ce_ connected events; an event type
% is named for what happened.  No plain value is the name of a frame.

% -- legal values shared by every type ------------------------------------

legal(time, weekday, one_of([monday, tuesday, wednesday, thursday, friday, saturday, sunday])).
legal(time, part_of_day, one_of([morning, afternoon, evening, night])).
legal(time, hour, between(0, 23)).
legal(location, room_name, one_of([kitchen, hallway, living_room, dining_room, bedroom, bathroom])).
legal(temporal_relation, relation, one_of([preceded_by, met_by, overlapped_by, during, finishes])).

% -- temporal relations ----------------------------------------------------

frame(tr_met_by, temporal_relation, [relation=met_by]).
frame(tr_preceded_by, temporal_relation, [relation=preceded_by]).

% -- locations --------------------------------------------------------------

% tested by an event's policy: the default policy, match(room_name)
frame(l_kitchen, location, [room_name=kitchen]).
frame(l_dining_room, location, [room_name=dining_room]).
frame(l_bathroom, location, [room_name=bathroom]).

% where it happened, not tested: a policy that never matches, so that
% synthesis draws the room from the legal ones
frame(la_kitchen, location, [room_name=kitchen]).
policy(la_kitchen, if([], no_match, [])).
frame(la_hallway, location, [room_name=hallway]).
policy(la_hallway, if([], no_match, [])).
frame(la_living_room, location, [room_name=living_room]).
policy(la_living_room, if([], no_match, [])).
frame(la_dining_room, location, [room_name=dining_room]).
policy(la_dining_room, if([], no_match, [])).
frame(la_bedroom, location, [room_name=bedroom]).
policy(la_bedroom, if([], no_match, [])).
frame(la_bathroom, location, [room_name=bathroom]).
policy(la_bathroom, if([], no_match, [])).

% -- the robot, the rooms and the people ------------------------------------

frame(o_robot, object, [name=robbie, class=robot]).
frame(o_kitchen, object, [name=the_kitchen, class=kitchen]).
frame(o_hallway, object, [name=the_hallway, class=hallway]).
frame(o_living_room, object, [name=the_living_room, class=living_room]).
frame(o_bedroom, object, [name=the_bedroom, class=bedroom]).
frame(o_bathroom, object, [name=the_bathroom, class=bathroom]).

% Alice lives here; her routines are hers (the name matters)
frame(o_alice, object, [name=alice, class=occupant]).
policy(o_alice, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_alice, name, one_of([alice, bob, carol])).

% two friends of class friend, told apart by name
frame(o_jack, object, [name=jack, class=friend]).
policy(o_jack, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_jack, name, one_of([jack, mia, noah, emma])).
frame(o_mia, object, [name=mia, class=friend]).
policy(o_mia, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_mia, name, one_of([jack, mia, noah, emma])).

% -- distractions: things a first observation saw that do not matter -------

frame(o_book, object, [name=book_1, class=book]).
legal(o_book, name, one_of([book_1, book_2, book_3])).
frame(o_cushion, object, [name=cushion_1, class=cushion]).
legal(o_cushion, name, one_of([cushion_1, cushion_2])).
frame(o_remote, object, [name=remote_1, class=remote_control]).
frame(o_shoe, object, [name=shoe_1, class=shoe]).
legal(o_shoe, name, one_of([shoe_1, shoe_2, shoe_3, shoe_4])).
frame(o_umbrella, object, [name=umbrella_1, class=umbrella]).
frame(o_keys, object, [name=keys_1, class=keys]).
legal(o_keys, name, one_of([keys_1, keys_2])).
frame(o_newspaper, object, [name=newspaper_1, class=newspaper]).
frame(o_cat, object, [name=tom, class=cat]).
legal(o_cat, name, one_of([tom, felix])).
frame(o_plant, object, [name=plant_1, class=plant]).
legal(o_plant, name, one_of([plant_1, plant_2, plant_3])).
frame(o_laptop, object, [name=laptop_1, class=laptop]).
frame(o_mug, object, [name=mug_1, class=mug]).
legal(o_mug, name, one_of([mug_1, mug_2, mug_3])).
frame(o_towel, object, [name=towel_1, class=towel]).
legal(o_towel, name, one_of([towel_1, towel_2])).
frame(o_vase, object, [name=vase_1, class=vase]).
legal(o_vase, name, one_of([vase_1, vase_2])).

% -- the robot's moves, shared by many sequences ----------------------------

frame(p_robot_at_kitchen, predicate, [name=at, arity=2, arguments=[o_robot, o_kitchen], negated=false]).
frame(p_robot_not_at_kitchen, predicate, [name=at, arity=2, arguments=[o_robot, o_kitchen], negated=true]).
frame(p_robot_at_hallway, predicate, [name=at, arity=2, arguments=[o_robot, o_hallway], negated=false]).
frame(p_robot_not_at_hallway, predicate, [name=at, arity=2, arguments=[o_robot, o_hallway], negated=true]).
frame(p_robot_at_living_room, predicate, [name=at, arity=2, arguments=[o_robot, o_living_room], negated=false]).
frame(p_robot_not_at_living_room, predicate, [name=at, arity=2, arguments=[o_robot, o_living_room], negated=true]).

% ===========================================================================
% ESL 1: stand-alone events, no connected events
% ===========================================================================

%% sequence bookshelf_noise: [bookshelf_moved]
sequence(bookshelf_noise, [bookshelf_moved]).
% a noisy observation: the bookshelf seemed to be behind the wall
frame(o_bookshelf, object, [name=bookshelf_1, class=bookshelf]).
frame(o_wall, object, [name=wall_1, class=wall]).
legal(o_wall, name, one_of([wall_1, wall_2, wall_3])).
frame(p_bookshelf_against_wall, predicate, [name=against, arity=2, arguments=[o_bookshelf, o_wall], negated=false]).
frame(p_bookshelf_not_against_wall, predicate, [name=against, arity=2, arguments=[o_bookshelf, o_wall], negated=true]).
frame(p_bookshelf_behind_wall, predicate, [name=behind, arity=2, arguments=[o_bookshelf, o_wall], negated=false]).
frame(a_bookshelf_moved, action, [name=shifts, preconditions=[p_bookshelf_against_wall],
                                  effects=[p_bookshelf_not_against_wall, p_bookshelf_behind_wall]]).
frame(t_bookshelf_moved, time, [weekday=wednesday, part_of_day=afternoon, hour=14]).
frame(bookshelf_moved, event, [action=a_bookshelf_moved, end_time=t_bookshelf_moved,
                               end_location=la_living_room, other_information=[o_book, o_plant]]).
policy(bookshelf_moved, if([], no_match, [if([match(action)], match, [])])).
event_type(bookshelf_moved).

%% sequence window_at_night: [window_left_open]
sequence(window_at_night, [window_left_open]).
% a window open at night matters (the heating, burglars); by day it does not
frame(o_window, object, [name=bedroom_window, class=window]).
legal(o_window, name, one_of([bedroom_window, kitchen_window, bathroom_window])).
frame(p_window_closed, predicate, [name=open, arity=1, arguments=[o_window], negated=true]).
frame(p_window_open, predicate, [name=open, arity=1, arguments=[o_window], negated=false]).
frame(a_window_left_open, action, [name=opens, preconditions=[p_window_closed], effects=[p_window_open]]).
frame(t_window_left_open, time, [weekday=tuesday, part_of_day=night, hour=23]).
policy(t_window_left_open, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(window_left_open, event, [action=a_window_left_open, end_time=t_window_left_open,
                                end_location=la_bedroom]).
policy(window_left_open, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(window_left_open).

%% sequence tap_running: [tap_left_running]
sequence(tap_running, [tap_left_running]).
% the bathroom tap left running (the bathroom matters: it floods)
frame(o_tap, object, [name=bathroom_tap, class=tap]).
legal(o_tap, name, one_of([bathroom_tap, basin_tap, bath_tap])).
frame(o_sink, object, [name=basin_1, class=sink]).
frame(p_tap_not_running, predicate, [name=running, arity=1, arguments=[o_tap], negated=true]).
frame(p_tap_running, predicate, [name=running, arity=1, arguments=[o_tap], negated=false]).
frame(p_water_in_sink, predicate, [name=filled, arity=1, arguments=[o_sink], negated=false]).
frame(a_tap_left_running, action, [name=turns_on, preconditions=[p_tap_not_running],
                                   effects=[p_tap_running, p_water_in_sink]]).
frame(t_tap_left_running, time, [weekday=thursday, part_of_day=morning, hour=8]).
frame(tap_left_running, event, [action=a_tap_left_running, end_time=t_tap_left_running,
                                end_location=l_bathroom, other_information=[o_towel]]).
policy(tap_left_running, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(tap_left_running).

%% sequence bathroom_light: [lights_left_on]
sequence(bathroom_light, [lights_left_on]).
frame(o_light, object, [name=bathroom_light, class=light]).
legal(o_light, name, one_of([bathroom_light, ceiling_light, mirror_light])).
frame(p_alice_in_bathroom, predicate, [name=inside, arity=2, arguments=[o_alice, o_bathroom], negated=false]).
frame(p_alice_not_in_bathroom, predicate, [name=inside, arity=2, arguments=[o_alice, o_bathroom], negated=true]).
frame(p_light_on, predicate, [name=switched_on, arity=1, arguments=[o_light], negated=false]).
frame(a_lights_left_on, action, [name=walks_out, preconditions=[p_alice_in_bathroom, p_light_on],
                                 effects=[p_alice_not_in_bathroom]]).
frame(t_lights_left_on, time, [weekday=sunday, part_of_day=evening, hour=21]).
frame(lights_left_on, event, [action=a_lights_left_on, end_time=t_lights_left_on,
                              end_location=la_bathroom, other_information=[o_towel, o_mug]]).
policy(lights_left_on, if([], no_match, [if([match(action)], match, [])])).
event_type(lights_left_on).

%% sequence dishwasher_done: [dishwasher_finished]
sequence(dishwasher_done, [dishwasher_finished]).
frame(o_dishwasher, object, [name=dishwasher_1, class=dishwasher]).
frame(o_dishes, object, [name=dishes_1, class=dishes]).
frame(p_dishwasher_running, predicate, [name=running, arity=1, arguments=[o_dishwasher], negated=false]).
frame(p_dishwasher_not_running, predicate, [name=running, arity=1, arguments=[o_dishwasher], negated=true]).
frame(p_dishes_clean, predicate, [name=clean, arity=1, arguments=[o_dishes], negated=false]).
frame(a_dishwasher_finished, action, [name=finishes_cycle, preconditions=[p_dishwasher_running],
                                      effects=[p_dishwasher_not_running, p_dishes_clean]]).
frame(t_dishwasher_finished, time, [weekday=monday, part_of_day=afternoon, hour=13]).
frame(dishwasher_finished, event, [action=a_dishwasher_finished, end_time=t_dishwasher_finished,
                                   end_location=l_kitchen]).
policy(dishwasher_finished, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(dishwasher_finished).

%% sequence letter_post: [letter_on_doormat]
sequence(letter_post, [letter_on_doormat]).
% looks like a delivery; the class of what lies on the doormat tells them apart
frame(o_letter, object, [name=letter_1, class=letter]).
legal(o_letter, name, one_of([letter_1, letter_2, postcard_1])).
frame(o_doormat, object, [name=doormat_1, class=doormat]).
frame(p_letter_not_on_doormat, predicate, [name=on, arity=2, arguments=[o_letter, o_doormat], negated=true]).
frame(p_letter_on_doormat, predicate, [name=on, arity=2, arguments=[o_letter, o_doormat], negated=false]).
frame(a_letter_on_doormat, action, [name=drops_through, preconditions=[p_letter_not_on_doormat],
                                    effects=[p_letter_on_doormat]]).
frame(t_letter_on_doormat, time, [weekday=saturday, part_of_day=morning, hour=10]).
frame(letter_on_doormat, event, [action=a_letter_on_doormat, end_time=t_letter_on_doormat,
                                 end_location=la_hallway, other_information=[o_umbrella]]).
policy(letter_on_doormat, if([], no_match, [if([match(action)], match, [])])).
event_type(letter_on_doormat).

%% sequence fridge_open: [fridge_door_left_open]
sequence(fridge_open, [fridge_door_left_open]).
frame(o_fridge, object, [name=fridge_1, class=fridge]).
frame(p_fridge_closed, predicate, [name=open, arity=1, arguments=[o_fridge], negated=true]).
frame(p_fridge_open, predicate, [name=open, arity=1, arguments=[o_fridge], negated=false]).
frame(a_fridge_door_left_open, action, [name=opens, preconditions=[p_fridge_closed], effects=[p_fridge_open]]).
frame(t_fridge_door_left_open, time, [weekday=friday, part_of_day=afternoon, hour=16]).
frame(fridge_door_left_open, event, [action=a_fridge_door_left_open, end_time=t_fridge_door_left_open,
                                     end_location=la_kitchen, other_information=[o_cat]]).
policy(fridge_door_left_open, if([], no_match, [if([match(action)], match, [])])).
event_type(fridge_door_left_open).

% ===========================================================================
% ESL 2
% ===========================================================================

%% sequence tv_off: [tv_left_on, turn_off_tv]
sequence(tv_off, [tv_left_on, turn_off_tv]).
% the tv left on at night, nobody in the living room
frame(o_tv, object, [name=tv_1, class=tv]).
frame(p_alice_in_living_room, predicate, [name=inside, arity=2, arguments=[o_alice, o_living_room], negated=false]).
frame(p_alice_not_in_living_room, predicate, [name=inside, arity=2, arguments=[o_alice, o_living_room], negated=true]).
frame(p_tv_on, predicate, [name=switched_on, arity=1, arguments=[o_tv], negated=false]).
frame(p_tv_off, predicate, [name=switched_on, arity=1, arguments=[o_tv], negated=true]).
frame(a_tv_left_on, action, [name=walks_out, preconditions=[p_alice_in_living_room, p_tv_on],
                             effects=[p_alice_not_in_living_room]]).
frame(t_tv_left_on, time, [weekday=saturday, part_of_day=night, hour=0]).
policy(t_tv_left_on, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(tv_left_on, event, [action=a_tv_left_on, end_time=t_tv_left_on, end_location=la_living_room,
                          other_information=[o_remote, o_cushion]]).
policy(tv_left_on, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(tv_left_on).

% turned off after the tv was seen left on, or once the robot came to the
% living room in the evening (sequences bedtime, evening_round, glass_long)
frame(a_turn_off_tv, action, [name=switches_off, preconditions=[p_tv_on], effects=[p_tv_off]]).
frame(t_turn_off_tv, time, [weekday=saturday, part_of_day=night, hour=0]).
frame(ce_turn_off_tv_after_tv_left_on, connected_event, [event=tv_left_on, temporal_relation=tr_preceded_by]).
frame(ce_turn_off_tv_after_robot_moves_to_living_room_evening, connected_event,
      [event=robot_moves_to_living_room_evening, temporal_relation=tr_met_by]).
frame(turn_off_tv, event, [action=a_turn_off_tv, end_time=t_turn_off_tv, end_location=la_living_room,
                           connected_events=[ce_turn_off_tv_after_tv_left_on,
                                             ce_turn_off_tv_after_robot_moves_to_living_room_evening]]).
policy(turn_off_tv, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(turn_off_tv).

%% sequence iron_off: [iron_left_on, turn_off_iron]
sequence(iron_off, [iron_left_on, turn_off_iron]).
frame(o_iron, object, [name=iron_1, class=iron]).
frame(p_alice_in_bedroom, predicate, [name=inside, arity=2, arguments=[o_alice, o_bedroom], negated=false]).
frame(p_alice_not_in_bedroom, predicate, [name=inside, arity=2, arguments=[o_alice, o_bedroom], negated=true]).
frame(p_iron_on, predicate, [name=switched_on, arity=1, arguments=[o_iron], negated=false]).
frame(p_iron_off, predicate, [name=switched_on, arity=1, arguments=[o_iron], negated=true]).
frame(o_ironing_board, object, [name=ironing_board_1, class=ironing_board]).
frame(p_iron_on_board, predicate, [name=on, arity=2, arguments=[o_iron, o_ironing_board], negated=false]).
frame(a_iron_left_on, action, [name=walks_out, preconditions=[p_alice_in_bedroom, p_iron_on, p_iron_on_board],
                               effects=[p_alice_not_in_bedroom]]).
frame(t_iron_left_on, time, [weekday=sunday, part_of_day=afternoon, hour=15]).
frame(iron_left_on, event, [action=a_iron_left_on, end_time=t_iron_left_on, end_location=la_bedroom,
                            other_information=[o_shoe]]).
policy(iron_left_on, if([], no_match, [if([match(action)], match, [])])).
event_type(iron_left_on).

frame(a_turn_off_iron, action, [name=switches_off, preconditions=[p_iron_on], effects=[p_iron_off]]).
frame(t_turn_off_iron, time, [weekday=sunday, part_of_day=afternoon, hour=15]).
frame(ce_turn_off_iron_after_iron_left_on, connected_event, [event=iron_left_on, temporal_relation=tr_preceded_by]).
frame(turn_off_iron, event, [action=a_turn_off_iron, end_time=t_turn_off_iron, end_location=la_bedroom,
                             connected_events=[ce_turn_off_iron_after_iron_left_on]]).
policy(turn_off_iron, if([], no_match, [if([match(action)], match, [])])).
event_type(turn_off_iron).

%% sequence fruit_pick_up: [fruit_falls, pick_up_fruit]
sequence(fruit_pick_up, [fruit_falls, pick_up_fruit]).
% the agent of 6.2.3.2 learned that picking the fruit up ends the trouble
frame(o_fruit, object, [name=apple_1, class=fruit]).
legal(o_fruit, name, one_of([apple_1, apple_2, orange_1, pear_1, banana_1])).
frame(o_bowl, object, [name=fruit_bowl, class=bowl]).
frame(o_floor, object, [name=floor_1, class=floor]).
frame(p_fruit_in_bowl, predicate, [name=inside, arity=2, arguments=[o_fruit, o_bowl], negated=false]).
frame(p_fruit_not_in_bowl, predicate, [name=inside, arity=2, arguments=[o_fruit, o_bowl], negated=true]).
frame(p_fruit_on_floor, predicate, [name=on, arity=2, arguments=[o_fruit, o_floor], negated=false]).
frame(p_fruit_not_on_floor, predicate, [name=on, arity=2, arguments=[o_fruit, o_floor], negated=true]).
frame(a_fruit_falls, action, [name=falls, preconditions=[p_fruit_in_bowl],
                              effects=[p_fruit_on_floor, p_fruit_not_in_bowl]]).
frame(t_fruit_falls, time, [weekday=thursday, part_of_day=afternoon, hour=17]).
frame(fruit_falls, event, [action=a_fruit_falls, end_time=t_fruit_falls, end_location=la_dining_room,
                           other_information=[o_newspaper, o_cat, o_vase]]).
policy(fruit_falls, if([], no_match, [if([match(action)], match, [])])).
event_type(fruit_falls).

frame(p_robot_holds_fruit, predicate, [name=holding, arity=2, arguments=[o_robot, o_fruit], negated=false]).
frame(p_robot_not_holds_fruit, predicate, [name=holding, arity=2, arguments=[o_robot, o_fruit], negated=true]).
frame(a_pick_up_fruit, action, [name=picks_up, preconditions=[p_fruit_on_floor],
                                effects=[p_robot_holds_fruit, p_fruit_not_on_floor]]).
frame(t_pick_up_fruit, time, [weekday=thursday, part_of_day=afternoon, hour=17]).
frame(ce_pick_up_fruit_after_fruit_falls, connected_event, [event=fruit_falls, temporal_relation=tr_met_by]).
frame(pick_up_fruit, event, [action=a_pick_up_fruit, end_time=t_pick_up_fruit, end_location=la_dining_room,
                             connected_events=[ce_pick_up_fruit_after_fruit_falls]]).
policy(pick_up_fruit, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(pick_up_fruit).

%% sequence monday_coffee: [jack_arrives_monday_morning, make_two_coffees]
sequence(monday_coffee, [jack_arrives_monday_morning, make_two_coffees]).
% Jack on a Monday morning: two cups of coffee (6.2.1)
frame(o_front_door, object, [name=front_door, class=door]).
frame(p_jack_away, predicate, [name=at_house, arity=1, arguments=[o_jack], negated=true]).
frame(p_jack_at_house, predicate, [name=at_house, arity=1, arguments=[o_jack], negated=false]).
frame(p_jack_in_hallway, predicate, [name=inside, arity=2, arguments=[o_jack, o_hallway], negated=false]).
frame(a_jack_arrives_monday, action, [name=arrives, preconditions=[p_jack_away],
                                      effects=[p_jack_at_house, p_jack_in_hallway]]).
frame(t_jack_arrives_monday_morning, time, [weekday=monday, part_of_day=morning, hour=9]).
policy(t_jack_arrives_monday_morning,
       if([], no_match, [if([match(weekday), match(part_of_day)], match, [])])).
frame(jack_arrives_monday_morning, event, [action=a_jack_arrives_monday, end_time=t_jack_arrives_monday_morning,
                                           end_location=la_hallway, other_information=[o_umbrella, o_keys]]).
policy(jack_arrives_monday_morning,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(jack_arrives_monday_morning).

% after Jack's Monday visit, or once the robot is in the kitchen (monday_visit)
frame(o_cup_a, object, [name=cup_1, class=cup]).
legal(o_cup_a, name, one_of([cup_1, cup_2, cup_3])).
frame(o_cup_b, object, [name=cup_4, class=cup]).
legal(o_cup_b, name, one_of([cup_4, cup_5, cup_6])).
frame(o_coffee, object, [name=coffee_1, class=coffee]).
frame(o_kettle, object, [name=kettle_1, class=kettle]).
frame(p_cup_a_empty, predicate, [name=empty, arity=1, arguments=[o_cup_a], negated=false]).
frame(p_cup_b_empty, predicate, [name=empty, arity=1, arguments=[o_cup_b], negated=false]).
frame(p_kettle_boiled, predicate, [name=boiled, arity=1, arguments=[o_kettle], negated=false]).
frame(p_coffee_in_cup_a, predicate, [name=contains, arity=2, arguments=[o_cup_a, o_coffee], negated=false]).
frame(p_coffee_in_cup_b, predicate, [name=contains, arity=2, arguments=[o_cup_b, o_coffee], negated=false]).
frame(a_make_two_coffees, action, [name=brews, preconditions=[p_cup_a_empty, p_cup_b_empty, p_kettle_boiled],
                                   effects=[p_coffee_in_cup_a, p_coffee_in_cup_b]]).
frame(t_make_two_coffees, time, [weekday=monday, part_of_day=morning, hour=9]).
frame(ce_make_two_coffees_after_jack_arrives_monday_morning, connected_event,
      [event=jack_arrives_monday_morning, temporal_relation=tr_preceded_by]).
frame(ce_make_two_coffees_after_robot_moves_to_kitchen, connected_event,
      [event=robot_moves_to_kitchen, temporal_relation=tr_met_by]).
frame(make_two_coffees, event, [action=a_make_two_coffees, end_time=t_make_two_coffees, end_location=la_kitchen,
                                connected_events=[ce_make_two_coffees_after_jack_arrives_monday_morning,
                                                  ce_make_two_coffees_after_robot_moves_to_kitchen]]).
policy(make_two_coffees, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(make_two_coffees).

%% sequence friday_beers: [jack_arrives_friday_evening, fetch_two_beers]
sequence(friday_beers, [jack_arrives_friday_evening, fetch_two_beers]).
% the same friend on a Friday evening: two bottles of beer (6.2.1)
frame(a_jack_arrives_friday, action, [name=arrives, preconditions=[p_jack_away],
                                      effects=[p_jack_at_house, p_jack_in_hallway]]).
frame(t_jack_arrives_friday_evening, time, [weekday=friday, part_of_day=evening, hour=19]).
policy(t_jack_arrives_friday_evening,
       if([], no_match, [if([match(weekday), match(part_of_day)], match, [])])).
frame(jack_arrives_friday_evening, event, [action=a_jack_arrives_friday, end_time=t_jack_arrives_friday_evening,
                                           end_location=la_hallway, other_information=[o_shoe]]).
policy(jack_arrives_friday_evening,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(jack_arrives_friday_evening).

% after a friend arrived on a Friday evening: Jack, or Mia (mia_friday)
frame(o_beer_a, object, [name=beer_1, class=beer]).
legal(o_beer_a, name, one_of([beer_1, beer_2, beer_3])).
frame(o_beer_b, object, [name=beer_4, class=beer]).
legal(o_beer_b, name, one_of([beer_4, beer_5, beer_6])).
frame(p_beer_a_in_fridge, predicate, [name=inside, arity=2, arguments=[o_beer_a, o_fridge], negated=false]).
frame(p_beer_b_in_fridge, predicate, [name=inside, arity=2, arguments=[o_beer_b, o_fridge], negated=false]).
frame(p_robot_holds_beer_a, predicate, [name=holding, arity=2, arguments=[o_robot, o_beer_a], negated=false]).
frame(p_robot_holds_beer_b, predicate, [name=holding, arity=2, arguments=[o_robot, o_beer_b], negated=false]).
frame(a_fetch_two_beers, action, [name=fetches, preconditions=[p_beer_a_in_fridge, p_beer_b_in_fridge],
                                  effects=[p_robot_holds_beer_a, p_robot_holds_beer_b]]).
frame(t_fetch_two_beers, time, [weekday=friday, part_of_day=evening, hour=19]).
frame(ce_fetch_two_beers_after_jack_arrives_friday_evening, connected_event,
      [event=jack_arrives_friday_evening, temporal_relation=tr_preceded_by]).
frame(ce_fetch_two_beers_after_mia_arrives_friday_evening, connected_event,
      [event=mia_arrives_friday_evening, temporal_relation=tr_preceded_by]).
frame(fetch_two_beers, event, [action=a_fetch_two_beers, end_time=t_fetch_two_beers, end_location=la_kitchen,
                               connected_events=[ce_fetch_two_beers_after_jack_arrives_friday_evening,
                                                 ce_fetch_two_beers_after_mia_arrives_friday_evening]]).
policy(fetch_two_beers, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(fetch_two_beers).

%% sequence parcel_in: [parcel_delivered, carry_parcel_inside]
sequence(parcel_in, [parcel_delivered, carry_parcel_inside]).
frame(o_parcel, object, [name=parcel_1, class=parcel]).
legal(o_parcel, name, one_of([parcel_1, parcel_2, parcel_3])).
frame(o_hall_table, object, [name=hall_table_1, class=hall_table]).
frame(o_doorbell, object, [name=doorbell_1, class=doorbell]).
frame(p_parcel_not_on_doormat, predicate, [name=on, arity=2, arguments=[o_parcel, o_doormat], negated=true]).
frame(p_parcel_on_doormat, predicate, [name=on, arity=2, arguments=[o_parcel, o_doormat], negated=false]).
frame(p_parcel_on_hall_table, predicate, [name=on, arity=2, arguments=[o_parcel, o_hall_table], negated=false]).
frame(p_doorbell_rang, predicate, [name=rang, arity=1, arguments=[o_doorbell], negated=false]).
frame(a_parcel_delivered, action, [name=delivers, preconditions=[p_parcel_not_on_doormat],
                                   effects=[p_parcel_on_doormat, p_doorbell_rang]]).
frame(t_parcel_delivered, time, [weekday=wednesday, part_of_day=morning, hour=11]).
frame(parcel_delivered, event, [action=a_parcel_delivered, end_time=t_parcel_delivered, end_location=la_hallway,
                                other_information=[o_umbrella, o_shoe]]).
policy(parcel_delivered, if([], no_match, [if([match(action)], match, [])])).
event_type(parcel_delivered).

frame(a_carry_parcel_inside, action, [name=carries, preconditions=[p_parcel_on_doormat],
                                      effects=[p_parcel_on_hall_table, p_parcel_not_on_doormat]]).
frame(t_carry_parcel_inside, time, [weekday=wednesday, part_of_day=morning, hour=11]).
frame(ce_carry_parcel_inside_after_parcel_delivered, connected_event,
      [event=parcel_delivered, temporal_relation=tr_preceded_by]).
frame(carry_parcel_inside, event, [action=a_carry_parcel_inside, end_time=t_carry_parcel_inside,
                                   end_location=la_hallway,
                                   connected_events=[ce_carry_parcel_inside_after_parcel_delivered]]).
policy(carry_parcel_inside, if([], no_match, [if([match(action)], match, [])])).
event_type(carry_parcel_inside).

%% sequence breakfast: [alice_wakes_up, make_breakfast]
sequence(breakfast, [alice_wakes_up, make_breakfast]).
frame(o_bed, object, [name=bed_1, class=bed]).
frame(p_alice_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_alice, o_bed], negated=false]).
frame(p_alice_not_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_alice, o_bed], negated=true]).
frame(a_alice_wakes_up, action, [name=gets_up, preconditions=[p_alice_in_bed], effects=[p_alice_not_in_bed]]).
frame(t_alice_wakes_up, time, [weekday=tuesday, part_of_day=morning, hour=7]).
policy(t_alice_wakes_up, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(alice_wakes_up, event, [action=a_alice_wakes_up, end_time=t_alice_wakes_up, end_location=la_bedroom,
                              other_information=[o_book]]).
policy(alice_wakes_up, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(alice_wakes_up).

% breakfast is made in the morning, after Alice got up or once the robot
% is in the kitchen (morning_round)
frame(o_plate, object, [name=plate_1, class=plate]).
legal(o_plate, name, one_of([plate_1, plate_2, plate_3])).
frame(o_toast, object, [name=toast_1, class=toast]).
frame(o_dining_table, object, [name=dining_table_1, class=dining_table]).
frame(p_plate_empty, predicate, [name=empty, arity=1, arguments=[o_plate], negated=false]).
frame(p_toast_on_plate, predicate, [name=on, arity=2, arguments=[o_toast, o_plate], negated=false]).
frame(p_plate_on_dining_table, predicate, [name=on, arity=2, arguments=[o_plate, o_dining_table], negated=false]).
frame(o_toaster, object, [name=toaster_1, class=toaster]).
frame(p_toast_in_toaster, predicate, [name=inside, arity=2, arguments=[o_toast, o_toaster], negated=false]).
frame(a_make_breakfast, action, [name=prepares, preconditions=[p_plate_empty, p_toast_in_toaster],
                                 effects=[p_toast_on_plate, p_plate_on_dining_table]]).
frame(t_make_breakfast, time, [weekday=tuesday, part_of_day=morning, hour=7]).
policy(t_make_breakfast, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_make_breakfast_after_alice_wakes_up, connected_event,
      [event=alice_wakes_up, temporal_relation=tr_preceded_by]).
frame(ce_make_breakfast_after_robot_moves_to_kitchen, connected_event,
      [event=robot_moves_to_kitchen, temporal_relation=tr_met_by]).
frame(make_breakfast, event, [action=a_make_breakfast, end_time=t_make_breakfast, end_location=la_kitchen,
                              connected_events=[ce_make_breakfast_after_alice_wakes_up,
                                                ce_make_breakfast_after_robot_moves_to_kitchen]]).
policy(make_breakfast, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(make_breakfast).

% ===========================================================================
% ESL 3
% ===========================================================================

%% sequence fruit_to_bin: [fruit_falls, pick_up_fruit, put_fruit_in_bin]
sequence(fruit_to_bin, [fruit_falls, pick_up_fruit, put_fruit_in_bin]).
frame(o_bin, object, [name=kitchen_bin, class=bin]).
frame(p_fruit_in_bin, predicate, [name=inside, arity=2, arguments=[o_fruit, o_bin], negated=false]).
frame(a_put_fruit_in_bin, action, [name=throws_away, preconditions=[p_robot_holds_fruit],
                                   effects=[p_fruit_in_bin, p_robot_not_holds_fruit]]).
frame(t_put_fruit_in_bin, time, [weekday=thursday, part_of_day=afternoon, hour=17]).
frame(ce_put_fruit_in_bin_after_pick_up_fruit, connected_event,
      [event=pick_up_fruit, temporal_relation=tr_preceded_by]).
frame(put_fruit_in_bin, event, [action=a_put_fruit_in_bin, end_time=t_put_fruit_in_bin, end_location=la_kitchen,
                                connected_events=[ce_put_fruit_in_bin_after_pick_up_fruit]]).
policy(put_fruit_in_bin, if([], no_match, [if([match(action)], match, [])])).
event_type(put_fruit_in_bin).

%% sequence broken_glass: [glass_breaks, sweep_up_glass, empty_dustpan_in_bin]
sequence(broken_glass, [glass_breaks, sweep_up_glass, empty_dustpan_in_bin]).
% only what happened matters, not when or where (6.2.1)
frame(o_glass, object, [name=glass_1, class=glass]).
legal(o_glass, name, one_of([glass_1, glass_2, glass_3, tumbler_1])).
frame(o_table, object, [name=kitchen_table, class=table]).
frame(p_glass_on_table, predicate, [name=on, arity=2, arguments=[o_glass, o_table], negated=false]).
frame(p_glass_not_on_table, predicate, [name=on, arity=2, arguments=[o_glass, o_table], negated=true]).
frame(p_glass_on_floor, predicate, [name=on, arity=2, arguments=[o_glass, o_floor], negated=false]).
frame(p_glass_not_on_floor, predicate, [name=on, arity=2, arguments=[o_glass, o_floor], negated=true]).
frame(p_glass_broken, predicate, [name=broken, arity=1, arguments=[o_glass], negated=false]).
frame(a_glass_breaks, action, [name=breaks, preconditions=[p_glass_on_table],
                               effects=[p_glass_on_floor, p_glass_broken, p_glass_not_on_table]]).
frame(t_glass_breaks, time, [weekday=tuesday, part_of_day=afternoon, hour=15]).
frame(glass_breaks, event, [action=a_glass_breaks, end_time=t_glass_breaks, end_location=la_kitchen,
                            other_information=[o_mug, o_newspaper, o_cat]]).
policy(glass_breaks, if([], no_match, [if([match(action)], match, [])])).
event_type(glass_breaks).

% swept up after the glass broke, or once the dustpan was fetched
% (glass_cleanup, glass_long)
frame(o_dustpan, object, [name=dustpan_1, class=dustpan]).
frame(p_robot_holds_dustpan, predicate, [name=holding, arity=2, arguments=[o_robot, o_dustpan], negated=false]).
frame(p_robot_not_holds_dustpan, predicate, [name=holding, arity=2, arguments=[o_robot, o_dustpan], negated=true]).
frame(p_glass_in_dustpan, predicate, [name=inside, arity=2, arguments=[o_glass, o_dustpan], negated=false]).
frame(p_glass_not_in_dustpan, predicate, [name=inside, arity=2, arguments=[o_glass, o_dustpan], negated=true]).
frame(a_sweep_up_glass, action, [name=sweeps, preconditions=[p_glass_on_floor, p_glass_broken, p_robot_holds_dustpan],
                                 effects=[p_glass_in_dustpan, p_glass_not_on_floor]]).
frame(t_sweep_up_glass, time, [weekday=tuesday, part_of_day=afternoon, hour=15]).
frame(ce_sweep_up_glass_after_glass_breaks, connected_event,
      [event=glass_breaks, temporal_relation=tr_preceded_by]).
frame(ce_sweep_up_glass_after_fetch_dustpan, connected_event,
      [event=fetch_dustpan, temporal_relation=tr_met_by]).
frame(sweep_up_glass, event, [action=a_sweep_up_glass, end_time=t_sweep_up_glass, end_location=la_kitchen,
                              connected_events=[ce_sweep_up_glass_after_glass_breaks,
                                                ce_sweep_up_glass_after_fetch_dustpan]]).
policy(sweep_up_glass, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(sweep_up_glass).

frame(p_glass_in_bin, predicate, [name=inside, arity=2, arguments=[o_glass, o_bin], negated=false]).
frame(a_empty_dustpan_in_bin, action, [name=empties, preconditions=[p_glass_in_dustpan],
                                       effects=[p_glass_in_bin, p_glass_not_in_dustpan]]).
frame(t_empty_dustpan_in_bin, time, [weekday=tuesday, part_of_day=afternoon, hour=15]).
frame(ce_empty_dustpan_in_bin_after_sweep_up_glass, connected_event,
      [event=sweep_up_glass, temporal_relation=tr_met_by]).
frame(empty_dustpan_in_bin, event, [action=a_empty_dustpan_in_bin, end_time=t_empty_dustpan_in_bin,
                                    end_location=la_kitchen,
                                    connected_events=[ce_empty_dustpan_in_bin_after_sweep_up_glass]]).
policy(empty_dustpan_in_bin, if([], no_match, [if([match(action)], match, [])])).
event_type(empty_dustpan_in_bin).

%% sequence oven_off: [oven_left_on, robot_moves_to_kitchen, turn_off_oven]
sequence(oven_off, [oven_left_on, robot_moves_to_kitchen, turn_off_oven]).
frame(o_oven, object, [name=oven_1, class=oven]).
frame(p_alice_in_kitchen, predicate, [name=inside, arity=2, arguments=[o_alice, o_kitchen], negated=false]).
frame(p_alice_not_in_kitchen, predicate, [name=inside, arity=2, arguments=[o_alice, o_kitchen], negated=true]).
frame(p_oven_on, predicate, [name=switched_on, arity=1, arguments=[o_oven], negated=false]).
frame(p_oven_off, predicate, [name=switched_on, arity=1, arguments=[o_oven], negated=true]).
frame(o_pizza, object, [name=pizza_1, class=pizza]).
frame(p_pizza_in_oven, predicate, [name=inside, arity=2, arguments=[o_pizza, o_oven], negated=false]).
frame(a_oven_left_on, action, [name=walks_out, preconditions=[p_alice_in_kitchen, p_oven_on, p_pizza_in_oven],
                               effects=[p_alice_not_in_kitchen]]).
frame(t_oven_left_on, time, [weekday=thursday, part_of_day=evening, hour=20]).
frame(oven_left_on, event, [action=a_oven_left_on, end_time=t_oven_left_on, end_location=la_kitchen,
                            other_information=[o_laptop]]).
policy(oven_left_on, if([], no_match, [if([match(action)], match, [])])).
event_type(oven_left_on).

% an intermediary event of many sequences: the robot goes to the kitchen
frame(a_robot_moves_to_kitchen, action, [name=goes_to, preconditions=[p_robot_not_at_kitchen],
                                         effects=[p_robot_at_kitchen]]).
frame(t_robot_moves_to_kitchen, time, [weekday=thursday, part_of_day=evening, hour=20]).
frame(ce_robot_moves_to_kitchen_after_oven_left_on, connected_event,
      [event=oven_left_on, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_kitchen_after_juice_spilled, connected_event,
      [event=juice_spilled, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_kitchen_after_jack_arrives_monday_morning, connected_event,
      [event=jack_arrives_monday_morning, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_kitchen_after_glass_breaks, connected_event,
      [event=glass_breaks, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_kitchen_after_alice_wakes_up, connected_event,
      [event=alice_wakes_up, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_kitchen_after_turn_off_iron, connected_event,
      [event=turn_off_iron, temporal_relation=tr_met_by]).
frame(robot_moves_to_kitchen, event, [action=a_robot_moves_to_kitchen, end_time=t_robot_moves_to_kitchen,
                                      end_location=la_kitchen,
                                      connected_events=[ce_robot_moves_to_kitchen_after_oven_left_on,
                                                        ce_robot_moves_to_kitchen_after_juice_spilled,
                                                        ce_robot_moves_to_kitchen_after_jack_arrives_monday_morning,
                                                        ce_robot_moves_to_kitchen_after_glass_breaks,
                                                        ce_robot_moves_to_kitchen_after_alice_wakes_up,
                                                        ce_robot_moves_to_kitchen_after_turn_off_iron]]).
policy(robot_moves_to_kitchen, if([], no_match, [if([match(action)], match, [])])).
event_type(robot_moves_to_kitchen).

frame(a_turn_off_oven, action, [name=switches_off, preconditions=[p_oven_on, p_robot_at_kitchen],
                                effects=[p_oven_off]]).
frame(t_turn_off_oven, time, [weekday=thursday, part_of_day=evening, hour=20]).
frame(ce_turn_off_oven_after_robot_moves_to_kitchen, connected_event,
      [event=robot_moves_to_kitchen, temporal_relation=tr_met_by]).
frame(turn_off_oven, event, [action=a_turn_off_oven, end_time=t_turn_off_oven, end_location=la_kitchen,
                             connected_events=[ce_turn_off_oven_after_robot_moves_to_kitchen]]).
policy(turn_off_oven, if([], no_match, [if([match(action)], match, [])])).
event_type(turn_off_oven).

%% sequence mia_friday: [mia_arrives_friday_evening, fetch_two_beers, serve_drinks]
sequence(mia_friday, [mia_arrives_friday_evening, fetch_two_beers, serve_drinks]).
% Mia, of class friend like Jack: told apart by her name.  Friday evenings,
% or seven in the evening on any day (two rules that conclude match, the
% second with an exception)
frame(p_mia_away, predicate, [name=at_house, arity=1, arguments=[o_mia], negated=true]).
frame(p_mia_at_house, predicate, [name=at_house, arity=1, arguments=[o_mia], negated=false]).
frame(p_mia_in_hallway, predicate, [name=inside, arity=2, arguments=[o_mia, o_hallway], negated=false]).
frame(a_mia_arrives, action, [name=arrives, preconditions=[p_mia_away],
                              effects=[p_mia_at_house, p_mia_in_hallway]]).
frame(t_mia_arrives_friday_evening, time, [weekday=friday, part_of_day=evening, hour=19]).
policy(t_mia_arrives_friday_evening,
       if([], no_match, [ if([match(weekday), match(part_of_day)], match, []),
                          if([match(hour)], match,
                             [if([mismatch(part_of_day)], no_match, [])]) ])).
frame(mia_arrives_friday_evening, event, [action=a_mia_arrives, end_time=t_mia_arrives_friday_evening,
                                          end_location=la_hallway, other_information=[o_keys]]).
policy(mia_arrives_friday_evening,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(mia_arrives_friday_evening).

% drinks served after the beers were fetched, or once the robot came to
% the living room (monday_visit, mia_evening, morning_round)
frame(o_tray, object, [name=tray_1, class=tray]).
frame(o_coffee_table, object, [name=coffee_table_1, class=coffee_table]).
frame(p_robot_holds_tray, predicate, [name=holding, arity=2, arguments=[o_robot, o_tray], negated=false]).
frame(p_robot_not_holds_tray, predicate, [name=holding, arity=2, arguments=[o_robot, o_tray], negated=true]).
frame(p_tray_on_coffee_table, predicate, [name=on, arity=2, arguments=[o_tray, o_coffee_table], negated=false]).
frame(a_serve_drinks, action, [name=serves, preconditions=[p_robot_holds_tray],
                               effects=[p_tray_on_coffee_table, p_robot_not_holds_tray]]).
frame(t_serve_drinks, time, [weekday=friday, part_of_day=evening, hour=20]).
frame(ce_serve_drinks_after_fetch_two_beers, connected_event,
      [event=fetch_two_beers, temporal_relation=tr_preceded_by]).
frame(ce_serve_drinks_after_robot_moves_to_living_room_morning, connected_event,
      [event=robot_moves_to_living_room_morning, temporal_relation=tr_met_by]).
frame(ce_serve_drinks_after_robot_moves_to_living_room_evening, connected_event,
      [event=robot_moves_to_living_room_evening, temporal_relation=tr_met_by]).
frame(serve_drinks, event, [action=a_serve_drinks, end_time=t_serve_drinks, end_location=la_living_room,
                            other_information=[o_cushion],
                            connected_events=[ce_serve_drinks_after_fetch_two_beers,
                                              ce_serve_drinks_after_robot_moves_to_living_room_morning,
                                              ce_serve_drinks_after_robot_moves_to_living_room_evening]]).
policy(serve_drinks, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(serve_drinks).

% ===========================================================================
% ESL 4
% ===========================================================================

%% sequence juice_spill: [juice_spilled, robot_moves_to_kitchen, fetch_mop, mop_up_juice]
sequence(juice_spill, [juice_spilled, robot_moves_to_kitchen, fetch_mop, mop_up_juice]).
% juice spilled in the dining room (the carpet): the room matters
frame(o_juice, object, [name=orange_juice, class=juice]).
legal(o_juice, name, one_of([orange_juice, apple_juice, grape_juice])).
frame(o_carton, object, [name=carton_1, class=carton]).
legal(o_carton, name, one_of([carton_1, carton_2])).
frame(p_juice_in_carton, predicate, [name=inside, arity=2, arguments=[o_juice, o_carton], negated=false]).
frame(p_juice_not_in_carton, predicate, [name=inside, arity=2, arguments=[o_juice, o_carton], negated=true]).
frame(p_carton_upright, predicate, [name=upright, arity=1, arguments=[o_carton], negated=false]).
frame(p_carton_not_upright, predicate, [name=upright, arity=1, arguments=[o_carton], negated=true]).
frame(p_juice_on_floor, predicate, [name=on, arity=2, arguments=[o_juice, o_floor], negated=false]).
frame(p_juice_not_on_floor, predicate, [name=on, arity=2, arguments=[o_juice, o_floor], negated=true]).
frame(a_juice_spilled, action, [name=spills, preconditions=[p_juice_in_carton, p_carton_upright],
                                effects=[p_juice_on_floor, p_carton_not_upright, p_juice_not_in_carton]]).
frame(t_juice_spilled, time, [weekday=sunday, part_of_day=morning, hour=9]).
frame(juice_spilled, event, [action=a_juice_spilled, end_time=t_juice_spilled, end_location=l_dining_room,
                             other_information=[o_newspaper, o_mug]]).
policy(juice_spilled, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(juice_spilled).

frame(o_mop, object, [name=mop_1, class=mop]).
frame(p_robot_holds_mop, predicate, [name=holding, arity=2, arguments=[o_robot, o_mop], negated=false]).
frame(p_robot_not_holds_mop, predicate, [name=holding, arity=2, arguments=[o_robot, o_mop], negated=true]).
frame(a_fetch_mop, action, [name=fetches, preconditions=[p_robot_at_kitchen, p_robot_not_holds_mop],
                            effects=[p_robot_holds_mop]]).
frame(t_fetch_mop, time, [weekday=sunday, part_of_day=morning, hour=9]).
frame(ce_fetch_mop_after_robot_moves_to_kitchen, connected_event,
      [event=robot_moves_to_kitchen, temporal_relation=tr_met_by]).
frame(fetch_mop, event, [action=a_fetch_mop, end_time=t_fetch_mop, end_location=la_kitchen,
                         connected_events=[ce_fetch_mop_after_robot_moves_to_kitchen]]).
policy(fetch_mop, if([], no_match, [if([match(action)], match, [])])).
event_type(fetch_mop).

frame(p_mop_wet, predicate, [name=wet, arity=1, arguments=[o_mop], negated=false]).
frame(a_mop_up_juice, action, [name=mops, preconditions=[p_juice_on_floor, p_robot_holds_mop],
                               effects=[p_juice_not_on_floor, p_mop_wet]]).
frame(t_mop_up_juice, time, [weekday=sunday, part_of_day=morning, hour=10]).
frame(ce_mop_up_juice_after_fetch_mop, connected_event,
      [event=fetch_mop, temporal_relation=tr_preceded_by]).
frame(mop_up_juice, event, [action=a_mop_up_juice, end_time=t_mop_up_juice, end_location=la_dining_room,
                            connected_events=[ce_mop_up_juice_after_fetch_mop]]).
policy(mop_up_juice, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(mop_up_juice).

%% sequence parcel_door: [parcel_delivered, carry_parcel_inside, front_door_left_open, close_front_door]
sequence(parcel_door, [parcel_delivered, carry_parcel_inside, front_door_left_open, close_front_door]).
frame(p_front_door_closed, predicate, [name=open, arity=1, arguments=[o_front_door], negated=true]).
frame(p_front_door_open, predicate, [name=open, arity=1, arguments=[o_front_door], negated=false]).
frame(a_front_door_left_open, action, [name=opens, preconditions=[p_front_door_closed],
                                       effects=[p_front_door_open]]).
frame(t_front_door_left_open, time, [weekday=wednesday, part_of_day=morning, hour=11]).
frame(ce_front_door_left_open_after_carry_parcel_inside, connected_event,
      [event=carry_parcel_inside, temporal_relation=tr_preceded_by]).
frame(front_door_left_open, event, [action=a_front_door_left_open, end_time=t_front_door_left_open,
                                    end_location=la_hallway, other_information=[o_umbrella],
                                    connected_events=[ce_front_door_left_open_after_carry_parcel_inside]]).
policy(front_door_left_open, if([], no_match, [if([match(action)], match, [])])).
event_type(front_door_left_open).

% the door closed after it was seen open, or once the robot reached the
% hallway (bedtime, mia_evening, morning_round, evening_round, glass_long)
frame(a_close_front_door, action, [name=closes, preconditions=[p_front_door_open],
                                   effects=[p_front_door_closed]]).
frame(t_close_front_door, time, [weekday=wednesday, part_of_day=morning, hour=11]).
frame(ce_close_front_door_after_front_door_left_open, connected_event,
      [event=front_door_left_open, temporal_relation=tr_preceded_by]).
frame(ce_close_front_door_after_robot_moves_to_hallway, connected_event,
      [event=robot_moves_to_hallway, temporal_relation=tr_met_by]).
frame(close_front_door, event, [action=a_close_front_door, end_time=t_close_front_door, end_location=la_hallway,
                                connected_events=[ce_close_front_door_after_front_door_left_open,
                                                  ce_close_front_door_after_robot_moves_to_hallway]]).
policy(close_front_door, if([], no_match, [if([match(action)], match, [])])).
event_type(close_front_door).

% ===========================================================================
% ESL 5
% ===========================================================================

%% sequence monday_visit: [jack_arrives_monday_morning, robot_moves_to_kitchen, make_two_coffees, robot_moves_to_living_room_morning, serve_drinks]
sequence(monday_visit, [jack_arrives_monday_morning, robot_moves_to_kitchen, make_two_coffees, robot_moves_to_living_room_morning, serve_drinks]).
% the robot goes to the living room: in the morning (to serve coffee or
% breakfast) or in the evening (to turn things off, or serve beer) -- the
% same action, told apart by the part of the day (6.2.1)
frame(a_robot_moves_to_living_room_morning, action, [name=goes_to, preconditions=[p_robot_not_at_living_room],
                                                     effects=[p_robot_at_living_room]]).
frame(t_robot_moves_to_living_room_morning, time, [weekday=monday, part_of_day=morning, hour=10]).
policy(t_robot_moves_to_living_room_morning, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_robot_moves_to_living_room_morning_after_make_two_coffees, connected_event,
      [event=make_two_coffees, temporal_relation=tr_met_by]).
frame(ce_robot_moves_to_living_room_morning_after_make_breakfast, connected_event,
      [event=make_breakfast, temporal_relation=tr_met_by]).
frame(robot_moves_to_living_room_morning, event,
      [action=a_robot_moves_to_living_room_morning, end_time=t_robot_moves_to_living_room_morning,
       end_location=la_living_room,
       connected_events=[ce_robot_moves_to_living_room_morning_after_make_two_coffees,
                         ce_robot_moves_to_living_room_morning_after_make_breakfast]]).
policy(robot_moves_to_living_room_morning,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(robot_moves_to_living_room_morning).

%% sequence bedtime: [alice_goes_to_bed, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]
sequence(bedtime, [alice_goes_to_bed, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]).
frame(a_alice_goes_to_bed, action, [name=lies_down, preconditions=[p_alice_not_in_bed], effects=[p_alice_in_bed]]).
frame(t_alice_goes_to_bed, time, [weekday=sunday, part_of_day=evening, hour=22]).
policy(t_alice_goes_to_bed, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(alice_goes_to_bed, event, [action=a_alice_goes_to_bed, end_time=t_alice_goes_to_bed,
                                 end_location=la_bedroom, other_information=[o_book, o_laptop]]).
policy(alice_goes_to_bed, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(alice_goes_to_bed).

frame(a_robot_moves_to_living_room_evening, action, [name=goes_to, preconditions=[p_robot_not_at_living_room],
                                                     effects=[p_robot_at_living_room]]).
frame(t_robot_moves_to_living_room_evening, time, [weekday=sunday, part_of_day=evening, hour=22]).
policy(t_robot_moves_to_living_room_evening, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_robot_moves_to_living_room_evening_after_alice_goes_to_bed, connected_event,
      [event=alice_goes_to_bed, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_living_room_evening_after_fetch_two_beers, connected_event,
      [event=fetch_two_beers, temporal_relation=tr_met_by]).
frame(ce_robot_moves_to_living_room_evening_after_turn_off_oven, connected_event,
      [event=turn_off_oven, temporal_relation=tr_met_by]).
frame(ce_robot_moves_to_living_room_evening_after_empty_dustpan_in_bin, connected_event,
      [event=empty_dustpan_in_bin, temporal_relation=tr_preceded_by]).
frame(robot_moves_to_living_room_evening, event,
      [action=a_robot_moves_to_living_room_evening, end_time=t_robot_moves_to_living_room_evening,
       end_location=la_living_room,
       connected_events=[ce_robot_moves_to_living_room_evening_after_alice_goes_to_bed,
                         ce_robot_moves_to_living_room_evening_after_fetch_two_beers,
                         ce_robot_moves_to_living_room_evening_after_turn_off_oven,
                         ce_robot_moves_to_living_room_evening_after_empty_dustpan_in_bin]]).
policy(robot_moves_to_living_room_evening,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(robot_moves_to_living_room_evening).

% the robot goes to the hallway: after the tv is off, the glass cleared up
% or the drinks served
frame(a_robot_moves_to_hallway, action, [name=goes_to, preconditions=[p_robot_not_at_hallway],
                                         effects=[p_robot_at_hallway]]).
frame(t_robot_moves_to_hallway, time, [weekday=sunday, part_of_day=evening, hour=22]).
frame(ce_robot_moves_to_hallway_after_turn_off_tv, connected_event,
      [event=turn_off_tv, temporal_relation=tr_met_by]).
frame(ce_robot_moves_to_hallway_after_empty_dustpan_in_bin, connected_event,
      [event=empty_dustpan_in_bin, temporal_relation=tr_preceded_by]).
frame(ce_robot_moves_to_hallway_after_serve_drinks, connected_event,
      [event=serve_drinks, temporal_relation=tr_preceded_by]).
frame(robot_moves_to_hallway, event, [action=a_robot_moves_to_hallway, end_time=t_robot_moves_to_hallway,
                                      end_location=la_hallway,
                                      connected_events=[ce_robot_moves_to_hallway_after_turn_off_tv,
                                                        ce_robot_moves_to_hallway_after_empty_dustpan_in_bin,
                                                        ce_robot_moves_to_hallway_after_serve_drinks]]).
policy(robot_moves_to_hallway, if([], no_match, [if([match(action)], match, [])])).
event_type(robot_moves_to_hallway).

% ===========================================================================
% ESL 6
% ===========================================================================

%% sequence glass_cleanup: [glass_breaks, robot_moves_to_kitchen, fetch_dustpan, sweep_up_glass, empty_dustpan_in_bin, robot_moves_to_hallway]
sequence(glass_cleanup, [glass_breaks, robot_moves_to_kitchen, fetch_dustpan, sweep_up_glass, empty_dustpan_in_bin, robot_moves_to_hallway]).
frame(a_fetch_dustpan, action, [name=fetches, preconditions=[p_robot_at_kitchen, p_robot_not_holds_dustpan],
                                effects=[p_robot_holds_dustpan]]).
frame(t_fetch_dustpan, time, [weekday=tuesday, part_of_day=afternoon, hour=15]).
frame(ce_fetch_dustpan_after_robot_moves_to_kitchen, connected_event,
      [event=robot_moves_to_kitchen, temporal_relation=tr_met_by]).
frame(fetch_dustpan, event, [action=a_fetch_dustpan, end_time=t_fetch_dustpan, end_location=la_kitchen,
                             connected_events=[ce_fetch_dustpan_after_robot_moves_to_kitchen]]).
policy(fetch_dustpan, if([], no_match, [if([match(action)], match, [])])).
event_type(fetch_dustpan).

%% sequence mia_evening: [mia_arrives_friday_evening, fetch_two_beers, robot_moves_to_living_room_evening, serve_drinks, robot_moves_to_hallway, close_front_door]
sequence(mia_evening, [mia_arrives_friday_evening, fetch_two_beers, robot_moves_to_living_room_evening, serve_drinks, robot_moves_to_hallway, close_front_door]).

% ===========================================================================
% ESL 7, 8 and 9: every type is defined above
% ===========================================================================

%% sequence morning_round: [alice_wakes_up, robot_moves_to_kitchen, make_breakfast, robot_moves_to_living_room_morning, serve_drinks, robot_moves_to_hallway, close_front_door]
sequence(morning_round, [alice_wakes_up, robot_moves_to_kitchen, make_breakfast, robot_moves_to_living_room_morning, serve_drinks, robot_moves_to_hallway, close_front_door]).

%% sequence evening_round: [iron_left_on, turn_off_iron, robot_moves_to_kitchen, turn_off_oven, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]
sequence(evening_round, [iron_left_on, turn_off_iron, robot_moves_to_kitchen, turn_off_oven, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]).

% the long sequence of 6.2.3.2: the glass cleared up, then the evening round
%% sequence glass_long: [glass_breaks, robot_moves_to_kitchen, fetch_dustpan, sweep_up_glass, empty_dustpan_in_bin, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]
sequence(glass_long, [glass_breaks, robot_moves_to_kitchen, fetch_dustpan, sweep_up_glass, empty_dustpan_in_bin, robot_moves_to_living_room_evening, turn_off_tv, robot_moves_to_hallway, close_front_door]).
