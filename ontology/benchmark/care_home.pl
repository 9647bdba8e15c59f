% A care-home (assisted-living) robot's benchmark in the format of
% prolog/synth.pl: 12 event types, each a generic frame below `event` with
% the values of a first observation (irrelevant ones included), a
% hand-crafted recall policy (thesis 6.2.2.1) and the legal values of the
% slots the synthesiser varies (6.2.2.2), grouped into 8 sequence types:
%
%   ESL   1  2  3
%   seqs  3  3  2      (15 positions for 12 types)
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
% or preceded_by.  A type that follows different types in different
% sequences (carer_arrives) lists one connected event for each (the items
% of a multivalued slot are alternatives).  Each sequence is a comment
%
%   %% sequence NAME: [Type1, Type2, ...]
%
% followed by the same as a term, placed above the types it introduces (a
% type is defined in the first sequence it occurs in).
%
% The world.  Two residents of class resident, Margaret and Harold, are
% told apart by their names only (o_margaret, o_harold: the name matters);
% any other person (a carer on shift, a visitor) and every thing (a call
% button, a pill cup, a plate, a window, a light) matters by its class, its
% name varying from one observation to the next.  Where an event happens
% is tested only where it matters (lunch in the dining room): any other
% location is an la_ROOM frame whose policy never matches, so synthesis
% draws its room from the legal ones; a time the event does not test has
% no policy (the default never matches) for the same reason.
%
% Difficulty.
%   - look-alikes: margaret_goes_to_bed and harold_goes_to_bed (the same
%     action by two residents of one class); margaret_takes_morning_pills
%     and margaret_takes_evening_pills (the same action, one frame, told
%     apart by the part of the day);
%   - alternatives: a visitor comes in visiting hours, in the afternoon or
%     on a Sunday at any time (two rules that conclude match), and the
%     carer comes after a fall or after a call (two connected events);
%   - list slots with two like items: lunch is two plates carried from the
%     trolley to the table;
%   - names that vary where only the class matters: the carer, the
%     visitor, the call button, the pills and their cup, the plates, the
%     window, the light, the bed, and the distractions.
%
% Frame names: o_ objects, p_ predicates, a_ actions, t_ times, l_ and la_
% locations, tr_ temporal relations, ce_ connected events; an event type
% is named for what happened.  No plain value is the name of a frame.

% -- legal values shared by every type ------------------------------------

legal(time, weekday, one_of([monday, tuesday, wednesday, thursday, friday, saturday, sunday])).
legal(time, part_of_day, one_of([morning, afternoon, evening, night])).
legal(time, hour, between(0, 23)).
legal(location, room_name, one_of([bedroom, bathroom, lounge, dining_room, corridor, reception, garden])).
legal(temporal_relation, relation, one_of([preceded_by, met_by, overlapped_by, during, finishes])).

% -- temporal relations ----------------------------------------------------

frame(tr_met_by, temporal_relation, [relation=met_by]).
frame(tr_preceded_by, temporal_relation, [relation=preceded_by]).

% -- locations --------------------------------------------------------------

% tested by an event's policy: the default policy, match(room_name)
frame(l_dining_room, location, [room_name=dining_room]).

% where it happened, not tested: a policy that never matches
frame(la_bedroom, location, [room_name=bedroom]).
policy(la_bedroom, if([], no_match, [])).
frame(la_bathroom, location, [room_name=bathroom]).
policy(la_bathroom, if([], no_match, [])).
frame(la_lounge, location, [room_name=lounge]).
policy(la_lounge, if([], no_match, [])).
frame(la_dining_room, location, [room_name=dining_room]).
policy(la_dining_room, if([], no_match, [])).
frame(la_corridor, location, [room_name=corridor]).
policy(la_corridor, if([], no_match, [])).
frame(la_reception, location, [room_name=reception]).
policy(la_reception, if([], no_match, [])).

% -- the people ---------------------------------------------------------------

% two residents of one class: who it is matters (the name)
frame(o_margaret, object, [name=margaret, class=resident]).
policy(o_margaret, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_margaret, name, one_of([margaret, harold, edith, walter, iris])).
frame(o_harold, object, [name=harold, class=resident]).
policy(o_harold, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_harold, name, one_of([margaret, harold, edith, walter, iris])).

% any resident (who pressed the call button, who was helped): the class
frame(o_resident, object, [name=edith, class=resident]).
legal(o_resident, name, one_of([margaret, harold, edith, walter, iris])).

% whoever is on shift, whoever comes to visit: the class
frame(o_carer, object, [name=anna, class=carer]).
legal(o_carer, name, one_of([anna, ben, chloe, dev, femi])).
frame(o_visitor, object, [name=susan, class=visitor]).
legal(o_visitor, name, one_of([susan, peter, linda, raj, tom])).

% -- places and fixtures ------------------------------------------------------

frame(o_floor, object, [name=floor_1, class=floor]).
legal(o_floor, name, one_of([floor_1, floor_2, floor_3])).
frame(o_care_home, object, [name=rosewood_house, class=care_home]).
frame(o_lounge, object, [name=main_lounge, class=lounge]).
legal(o_lounge, name, one_of([main_lounge, quiet_lounge])).
frame(o_dining_table, object, [name=dining_table_1, class=dining_table]).
legal(o_dining_table, name, one_of([dining_table_1, dining_table_2, dining_table_3])).

% -- distractions: things a first observation saw that do not matter ---------

frame(o_walking_frame, object, [name=walking_frame_1, class=walking_frame]).
legal(o_walking_frame, name, one_of([walking_frame_1, walking_frame_2, walking_frame_3])).
frame(o_towel, object, [name=towel_1, class=towel]).
legal(o_towel, name, one_of([towel_1, towel_2])).
frame(o_cardigan, object, [name=cardigan_1, class=cardigan]).
legal(o_cardigan, name, one_of([cardigan_1, cardigan_2])).
frame(o_spectacles, object, [name=spectacles_1, class=spectacles]).
legal(o_spectacles, name, one_of([spectacles_1, spectacles_2, reading_glasses_1])).
frame(o_hearing_aid, object, [name=hearing_aid_1, class=hearing_aid]).
frame(o_water_jug, object, [name=water_jug_1, class=water_jug]).
legal(o_water_jug, name, one_of([water_jug_1, water_jug_2])).
frame(o_newspaper, object, [name=newspaper_1, class=newspaper]).
frame(o_tv_remote, object, [name=remote_1, class=remote_control]).
frame(o_flowers, object, [name=flowers_1, class=flowers]).
legal(o_flowers, name, one_of([flowers_1, flowers_2])).
frame(o_photo, object, [name=photo_frame_1, class=photo_frame]).
frame(o_wheelchair, object, [name=wheelchair_1, class=wheelchair]).
legal(o_wheelchair, name, one_of([wheelchair_1, wheelchair_2])).
frame(o_blanket, object, [name=blanket_1, class=blanket]).
legal(o_blanket, name, one_of([blanket_1, blanket_2, blanket_3])).

% ===========================================================================
% ESL 1: stand-alone events, no connected events
% ===========================================================================

%% sequence morning_medication: [margaret_takes_morning_pills]
sequence(morning_medication, [margaret_takes_morning_pills]).
% Margaret takes the pills in her cup; the morning dose and the evening
% dose (below) are the same action, one frame, told apart by the part of
% the day
frame(o_pills, object, [name=dose_1, class=tablets]).
legal(o_pills, name, one_of([dose_1, dose_2, dose_3, dose_4])).
frame(o_pill_cup, object, [name=pill_cup_1, class=pill_cup]).
legal(o_pill_cup, name, one_of([pill_cup_1, pill_cup_2, pill_cup_3])).
frame(p_pills_in_cup, predicate, [name=inside, arity=2, arguments=[o_pills, o_pill_cup], negated=false]).
frame(p_pills_not_in_cup, predicate, [name=inside, arity=2, arguments=[o_pills, o_pill_cup], negated=true]).
frame(p_margaret_swallowed_pills, predicate, [name=swallowed, arity=2, arguments=[o_margaret, o_pills],
                                              negated=false]).
frame(a_margaret_takes_pills, action, [name=takes, preconditions=[p_pills_in_cup],
                                       effects=[p_pills_not_in_cup, p_margaret_swallowed_pills]]).
frame(t_margaret_takes_morning_pills, time, [weekday=monday, part_of_day=morning, hour=8]).
policy(t_margaret_takes_morning_pills, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(margaret_takes_morning_pills, event,
      [action=a_margaret_takes_pills, end_time=t_margaret_takes_morning_pills,
       end_location=la_dining_room, other_information=[o_water_jug, o_spectacles]]).
policy(margaret_takes_morning_pills,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(margaret_takes_morning_pills).

%% sequence visiting_hours: [visitor_arrives]
sequence(visiting_hours, [visitor_arrives]).
% a visitor signs in at reception during visiting hours: any afternoon, or
% a Sunday at any time (two rules that conclude match); who it is does not
% matter
frame(o_visitors_book, object, [name=visitors_book_1, class=visitors_book]).
frame(p_visitor_not_in_home, predicate, [name=inside, arity=2, arguments=[o_visitor, o_care_home], negated=true]).
frame(p_visitor_in_home, predicate, [name=inside, arity=2, arguments=[o_visitor, o_care_home], negated=false]).
frame(p_visitor_signed_in, predicate, [name=signed, arity=2, arguments=[o_visitor, o_visitors_book],
                                       negated=false]).
frame(a_visitor_arrives, action, [name=arrives, preconditions=[p_visitor_not_in_home],
                                  effects=[p_visitor_in_home, p_visitor_signed_in]]).
frame(t_visitor_arrives, time, [weekday=sunday, part_of_day=afternoon, hour=15]).
policy(t_visitor_arrives,
       if([], no_match, [ if([match(part_of_day)], match, []),
                          if([match(weekday)], match, []) ])).
frame(visitor_arrives, event, [action=a_visitor_arrives, end_time=t_visitor_arrives,
                               end_location=la_reception, other_information=[o_flowers, o_newspaper]]).
policy(visitor_arrives, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(visitor_arrives).

%% sequence lunchtime: [lunch_served]
sequence(lunchtime, [lunch_served]).
% two plates carried from the trolley to a table: in the dining room (a
% tray in a resident's room is another matter)
frame(o_plate_a, object, [name=plate_1, class=plate]).
legal(o_plate_a, name, one_of([plate_1, plate_2, plate_3])).
frame(o_plate_b, object, [name=plate_4, class=plate]).
legal(o_plate_b, name, one_of([plate_4, plate_5, plate_6])).
frame(o_trolley, object, [name=meal_trolley_1, class=meal_trolley]).
legal(o_trolley, name, one_of([meal_trolley_1, meal_trolley_2])).
frame(p_plate_a_on_trolley, predicate, [name=on, arity=2, arguments=[o_plate_a, o_trolley], negated=false]).
frame(p_plate_b_on_trolley, predicate, [name=on, arity=2, arguments=[o_plate_b, o_trolley], negated=false]).
frame(p_plate_a_on_table, predicate, [name=on, arity=2, arguments=[o_plate_a, o_dining_table], negated=false]).
frame(p_plate_b_on_table, predicate, [name=on, arity=2, arguments=[o_plate_b, o_dining_table], negated=false]).
frame(a_serve_lunch, action, [name=serves, preconditions=[p_plate_a_on_trolley, p_plate_b_on_trolley],
                              effects=[p_plate_a_on_table, p_plate_b_on_table]]).
frame(t_lunch_served, time, [weekday=tuesday, part_of_day=afternoon, hour=12]).
frame(lunch_served, event, [action=a_serve_lunch, end_time=t_lunch_served, end_location=l_dining_room,
                            other_information=[o_water_jug, o_wheelchair, o_newspaper]]).
policy(lunch_served, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(lunch_served).

% ===========================================================================
% ESL 2
% ===========================================================================

%% sequence fall_response: [margaret_falls, carer_arrives]
sequence(fall_response, [margaret_falls, carer_arrives]).
% Margaret falls (where or when does not matter: she falls)
frame(p_margaret_standing, predicate, [name=standing, arity=1, arguments=[o_margaret], negated=false]).
frame(p_margaret_not_standing, predicate, [name=standing, arity=1, arguments=[o_margaret], negated=true]).
frame(p_margaret_on_floor, predicate, [name=on, arity=2, arguments=[o_margaret, o_floor], negated=false]).
frame(a_margaret_falls, action, [name=falls, preconditions=[p_margaret_standing],
                                 effects=[p_margaret_on_floor, p_margaret_not_standing]]).
frame(t_margaret_falls, time, [weekday=thursday, part_of_day=morning, hour=7]).
frame(margaret_falls, event, [action=a_margaret_falls, end_time=t_margaret_falls, end_location=la_bathroom,
                              other_information=[o_walking_frame, o_towel]]).
policy(margaret_falls, if([], no_match, [if([match(action)], match, [])])).
event_type(margaret_falls).

% a carer comes to a resident: after a fall, or after a call (night_call,
% call_for_help); whoever is on shift
frame(p_carer_not_with_resident, predicate, [name=attending, arity=2, arguments=[o_carer, o_resident],
                                             negated=true]).
frame(p_carer_with_resident, predicate, [name=attending, arity=2, arguments=[o_carer, o_resident],
                                         negated=false]).
frame(a_carer_arrives, action, [name=comes_to, preconditions=[p_carer_not_with_resident],
                                effects=[p_carer_with_resident]]).
frame(t_carer_arrives, time, [weekday=thursday, part_of_day=morning, hour=7]).
frame(ce_carer_arrives_after_margaret_falls, connected_event,
      [event=margaret_falls, temporal_relation=tr_preceded_by]).
frame(ce_carer_arrives_after_call_button_pressed, connected_event,
      [event=call_button_pressed, temporal_relation=tr_preceded_by]).
frame(carer_arrives, event, [action=a_carer_arrives, end_time=t_carer_arrives, end_location=la_bathroom,
                             other_information=[o_walking_frame],
                             connected_events=[ce_carer_arrives_after_margaret_falls,
                                               ce_carer_arrives_after_call_button_pressed]]).
policy(carer_arrives, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(carer_arrives).

%% sequence evening_medication: [margaret_takes_evening_pills, harold_misses_medication]
sequence(evening_medication, [margaret_takes_evening_pills, harold_misses_medication]).
% the same action as the morning dose, in the evening
frame(t_margaret_takes_evening_pills, time, [weekday=monday, part_of_day=evening, hour=18]).
policy(t_margaret_takes_evening_pills, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(margaret_takes_evening_pills, event,
      [action=a_margaret_takes_pills, end_time=t_margaret_takes_evening_pills,
       end_location=la_dining_room, other_information=[o_water_jug, o_cardigan]]).
policy(margaret_takes_evening_pills,
       if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(margaret_takes_evening_pills).

% next on the round, Harold leaves the table with his pills still in the cup
frame(p_harold_at_table, predicate, [name=sitting_at, arity=2, arguments=[o_harold, o_dining_table],
                                     negated=false]).
frame(p_harold_not_at_table, predicate, [name=sitting_at, arity=2, arguments=[o_harold, o_dining_table],
                                         negated=true]).
frame(p_harold_missed_pills, predicate, [name=missed_dose, arity=2, arguments=[o_harold, o_pills],
                                         negated=false]).
frame(a_harold_misses_medication, action, [name=leaves, preconditions=[p_harold_at_table, p_pills_in_cup],
                                           effects=[p_harold_not_at_table, p_harold_missed_pills]]).
frame(t_harold_misses_medication, time, [weekday=monday, part_of_day=evening, hour=18]).
frame(ce_harold_misses_medication_after_margaret_takes_evening_pills, connected_event,
      [event=margaret_takes_evening_pills, temporal_relation=tr_met_by]).
frame(harold_misses_medication, event,
      [action=a_harold_misses_medication, end_time=t_harold_misses_medication,
       end_location=la_dining_room, other_information=[o_hearing_aid, o_water_jug],
       connected_events=[ce_harold_misses_medication_after_margaret_takes_evening_pills]]).
policy(harold_misses_medication, if([], no_match, [if([match(action)], match, [])])).
event_type(harold_misses_medication).

%% sequence call_for_help: [call_button_pressed, carer_arrives]
sequence(call_for_help, [call_button_pressed, carer_arrives]).
% a resident presses the call button in their room (which button, who:
% only that one was pressed)
frame(o_call_button, object, [name=call_button_room_7, class=call_button]).
legal(o_call_button, name, one_of([call_button_room_3, call_button_room_7, call_button_room_12,
                                   call_button_bathroom_2])).
frame(p_call_button_not_lit, predicate, [name=lit, arity=1, arguments=[o_call_button], negated=true]).
frame(p_call_button_lit, predicate, [name=lit, arity=1, arguments=[o_call_button], negated=false]).
frame(p_resident_pressed_button, predicate, [name=pressed, arity=2, arguments=[o_resident, o_call_button],
                                             negated=false]).
frame(a_call_button_pressed, action, [name=presses, preconditions=[p_call_button_not_lit],
                                      effects=[p_call_button_lit, p_resident_pressed_button]]).
frame(t_call_button_pressed, time, [weekday=saturday, part_of_day=night, hour=2]).
frame(ce_call_button_pressed_after_harold_goes_to_bed, connected_event,
      [event=harold_goes_to_bed, temporal_relation=tr_preceded_by]).
frame(call_button_pressed, event, [action=a_call_button_pressed, end_time=t_call_button_pressed,
                                   end_location=la_bedroom, other_information=[o_spectacles, o_blanket],
                                   connected_events=[ce_call_button_pressed_after_harold_goes_to_bed]]).
policy(call_button_pressed, if([], no_match, [if([match(action)], match, [])])).
event_type(call_button_pressed).

% ===========================================================================
% ESL 3
% ===========================================================================

%% sequence night_call: [harold_goes_to_bed, call_button_pressed, carer_arrives]
sequence(night_call, [harold_goes_to_bed, call_button_pressed, carer_arrives]).
% Harold goes to bed (whenever he does); Margaret's bedtime below is the
% same action by another resident of the class
frame(o_bed_h, object, [name=bed_room_7, class=bed]).
legal(o_bed_h, name, one_of([bed_room_3, bed_room_7, bed_room_12])).
frame(p_harold_not_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_harold, o_bed_h], negated=true]).
frame(p_harold_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_harold, o_bed_h], negated=false]).
frame(a_harold_goes_to_bed, action, [name=lies_down, preconditions=[p_harold_not_in_bed],
                                     effects=[p_harold_in_bed]]).
frame(t_harold_goes_to_bed, time, [weekday=friday, part_of_day=evening, hour=22]).
frame(harold_goes_to_bed, event, [action=a_harold_goes_to_bed, end_time=t_harold_goes_to_bed,
                                  end_location=la_bedroom,
                                  other_information=[o_hearing_aid, o_tv_remote, o_photo]]).
policy(harold_goes_to_bed, if([], no_match, [if([match(action)], match, [])])).
event_type(harold_goes_to_bed).

%% sequence bedtime_round: [margaret_goes_to_bed, lights_left_on, window_left_open_at_night]
sequence(bedtime_round, [margaret_goes_to_bed, lights_left_on, window_left_open_at_night]).
% Margaret goes to bed in the evening (a nap in the afternoon is not this)
frame(o_bed_m, object, [name=bed_room_3, class=bed]).
legal(o_bed_m, name, one_of([bed_room_3, bed_room_7, bed_room_12])).
frame(p_margaret_not_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_margaret, o_bed_m],
                                         negated=true]).
frame(p_margaret_in_bed, predicate, [name=lying_in, arity=2, arguments=[o_margaret, o_bed_m], negated=false]).
frame(a_margaret_goes_to_bed, action, [name=lies_down, preconditions=[p_margaret_not_in_bed],
                                       effects=[p_margaret_in_bed]]).
frame(t_margaret_goes_to_bed, time, [weekday=friday, part_of_day=evening, hour=21]).
policy(t_margaret_goes_to_bed, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(margaret_goes_to_bed, event, [action=a_margaret_goes_to_bed, end_time=t_margaret_goes_to_bed,
                                    end_location=la_bedroom,
                                    other_information=[o_spectacles, o_cardigan, o_walking_frame]]).
policy(margaret_goes_to_bed, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(margaret_goes_to_bed).

% the last resident leaves the lounge at night with a light still on
frame(o_light, object, [name=lounge_light_1, class=light]).
legal(o_light, name, one_of([lounge_light_1, lounge_light_2, reading_lamp_1, standard_lamp_1])).
frame(p_light_on, predicate, [name=switched_on, arity=1, arguments=[o_light], negated=false]).
frame(p_resident_in_lounge, predicate, [name=inside, arity=2, arguments=[o_resident, o_lounge], negated=false]).
frame(p_resident_not_in_lounge, predicate, [name=inside, arity=2, arguments=[o_resident, o_lounge],
                                            negated=true]).
frame(a_lights_left_on, action, [name=walks_out, preconditions=[p_resident_in_lounge, p_light_on],
                                 effects=[p_resident_not_in_lounge]]).
frame(t_lights_left_on, time, [weekday=friday, part_of_day=night, hour=23]).
policy(t_lights_left_on, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_lights_left_on_after_margaret_goes_to_bed, connected_event,
      [event=margaret_goes_to_bed, temporal_relation=tr_preceded_by]).
frame(lights_left_on, event, [action=a_lights_left_on, end_time=t_lights_left_on, end_location=la_lounge,
                              other_information=[o_tv_remote, o_blanket, o_newspaper],
                              connected_events=[ce_lights_left_on_after_margaret_goes_to_bed]]).
policy(lights_left_on, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(lights_left_on).

% on the same night round: a window found open, the room going cold
frame(o_window, object, [name=window_room_3, class=window]).
legal(o_window, name, one_of([window_room_3, window_room_7, window_room_12, corridor_window_1,
                              lounge_window_1])).
frame(o_room, object, [name=room_3, class=residents_room]).
legal(o_room, name, one_of([room_3, room_7, room_12])).
frame(p_window_closed, predicate, [name=open, arity=1, arguments=[o_window], negated=true]).
frame(p_window_open, predicate, [name=open, arity=1, arguments=[o_window], negated=false]).
frame(p_room_cold, predicate, [name=cold, arity=1, arguments=[o_room], negated=false]).
frame(a_window_left_open, action, [name=opens, preconditions=[p_window_closed],
                                   effects=[p_window_open, p_room_cold]]).
frame(t_window_left_open_at_night, time, [weekday=friday, part_of_day=night, hour=23]).
policy(t_window_left_open_at_night, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_window_left_open_at_night_after_lights_left_on, connected_event,
      [event=lights_left_on, temporal_relation=tr_met_by]).
frame(window_left_open_at_night, event,
      [action=a_window_left_open, end_time=t_window_left_open_at_night, end_location=la_corridor,
       other_information=[o_flowers],
       connected_events=[ce_window_left_open_at_night_after_lights_left_on]]).
policy(window_left_open_at_night, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(window_left_open_at_night).
