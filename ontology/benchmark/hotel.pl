% A hotel service robot's benchmark in the format of prolog/synth.pl: 13
% event types of a robot in a small hotel (reception, porterage,
% breakfast, the bar, housekeeping, the lift), each a generic frame below
% `event` with the values of a first observation (irrelevant ones
% included), a hand-crafted recall policy (thesis 6.2.2.1) and the legal
% values of the slots the synthesiser varies (6.2.2.2), grouped into 8
% sequence types:
%
%   ESL   1  2  3
%   seqs  3  3  2      (15 positions for 13 types)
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
% sequences (duty_manager_called) lists one connected event for each (the
% items of a multivalued slot are alternatives).  Each sequence is a
% comment
%
%   %% sequence NAME: [Type1, Type2, ...]
%
% followed by the same as a term, placed above the types it introduces (a
% type is defined in the first sequence it occurs in; later sequences only
% name it).
%
% The world.  Two regular guests of class guest, Ms Lindqvist and Mr
% Okafor, are told apart by their names only (o_lindqvist, o_okafor: the
% name matters), and so is the housekeepers' master key card (o_master_key:
% of class key_card like every room's card, but losing it is a security
% incident, losing a room's card is not).  Any other guest, the duty
% manager on shift, and every other thing (a room's key card, a suitcase,
% a plate, a drink, a fire door, the lift) matters by its class, its name
% varying from one observation to the next.  Where an event happens is
% tested only where it matters (breakfast in the breakfast room or in a
% guest's room): any other location is an la_ROOM frame whose policy never
% matches, so synthesis draws its room from the legal ones; a time the
% event does not test has no policy (the default never matches) for the
% same reason.
%
% Difficulty.
%   - look-alikes: lindqvist_checks_in and okafor_checks_in (the same
%     action by two guests of one class: who); guest_checks_out and
%     guest_checks_out_late (one action, one frame, told apart by the part
%     of the day: when); breakfast_served and breakfast_in_room (one
%     action, told apart by the room it is served in: where);
%   - alternatives: a drink is served in bar hours, any evening or on a
%     Saturday at any time (two rules that conclude match), and the duty
%     manager is called after a fall, a stuck lift or a lost master key
%     (three connected events);
%   - list slots with two like items: the porter carries two suitcases,
%     breakfast is two plates carried from the trolley to a table;
%   - names that vary where only the class matters: the departing guest,
%     the guest who falls, is served or is stuck in the lift, the duty
%     manager, the key cards, suitcases, plates, drinks, fire doors, door
%     stops, floors and every distraction;
%   - identity that matters: the two regulars, and the master key card.
%
% Frame names: o_ objects, p_ predicates, a_ actions, t_ times, l_ and la_
% locations, tr_ temporal relations, ce_ connected events; an event type
% is named for what happened.  No plain value is the name of a frame.

% -- legal values shared by every type ------------------------------------

legal(time, weekday, one_of([monday, tuesday, wednesday, thursday, friday, saturday, sunday])).
legal(time, part_of_day, one_of([morning, afternoon, evening, night])).
legal(time, hour, between(0, 23)).
legal(location, room_name, one_of([reception, lobby, breakfast_room, bar, guest_room, corridor,
                                   lift_lobby, stairwell, kitchen])).
legal(temporal_relation, relation, one_of([preceded_by, met_by, overlapped_by, during, finishes])).

% -- temporal relations ----------------------------------------------------

frame(tr_met_by, temporal_relation, [relation=met_by]).
frame(tr_preceded_by, temporal_relation, [relation=preceded_by]).

% -- locations --------------------------------------------------------------

% tested by an event's policy: the default policy, match(room_name)
frame(l_breakfast_room, location, [room_name=breakfast_room]).
frame(l_guest_room, location, [room_name=guest_room]).

% where it happened, not tested: a policy that never matches
frame(la_reception, location, [room_name=reception]).
policy(la_reception, if([], no_match, [])).
frame(la_breakfast_room, location, [room_name=breakfast_room]).
policy(la_breakfast_room, if([], no_match, [])).
frame(la_bar, location, [room_name=bar]).
policy(la_bar, if([], no_match, [])).
frame(la_corridor, location, [room_name=corridor]).
policy(la_corridor, if([], no_match, [])).
frame(la_lift_lobby, location, [room_name=lift_lobby]).
policy(la_lift_lobby, if([], no_match, [])).
frame(la_stairwell, location, [room_name=stairwell]).
policy(la_stairwell, if([], no_match, [])).

% -- the people ---------------------------------------------------------------

% two regulars of one class: who it is matters (the name)
frame(o_lindqvist, object, [name=lindqvist, class=guest]).
policy(o_lindqvist, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_lindqvist, name, one_of([lindqvist, okafor, moreau, tanaka, brennan, schmidt])).
frame(o_okafor, object, [name=okafor, class=guest]).
policy(o_okafor, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_okafor, name, one_of([lindqvist, okafor, moreau, tanaka, brennan, schmidt])).

% any guest (who checks out, falls, is served, is stuck in the lift): the class
frame(o_guest, object, [name=moreau, class=guest]).
legal(o_guest, name, one_of([lindqvist, okafor, moreau, tanaka, brennan, schmidt])).

% whoever is the duty manager on shift: the class
frame(o_duty_manager, object, [name=priya, class=duty_manager]).
legal(o_duty_manager, name, one_of([priya, marco, helen, yusuf])).

% -- places and fixtures ------------------------------------------------------

frame(o_hotel, object, [name=harbour_view_hotel, class=hotel]).
frame(o_key_rack, object, [name=key_rack_1, class=key_rack]).
frame(o_lobby, object, [name=main_lobby, class=lobby]).
frame(o_guest_room, object, [name=room_7, class=guest_room]).
legal(o_guest_room, name, one_of([room_1, room_3, room_5, room_7, room_9, room_12])).
frame(o_table, object, [name=table_4, class=table]).
legal(o_table, name, one_of([table_1, table_2, table_4, table_6, room_7_table, room_12_table])).

% a room's key card: any one of them (the class)
frame(o_key_card, object, [name=key_card_room_7, class=key_card]).
legal(o_key_card, name, one_of([key_card_room_1, key_card_room_3, key_card_room_5, key_card_room_7,
                                key_card_room_9, key_card_room_12])).

% -- distractions: things a first observation saw that do not matter ---------

frame(o_umbrella, object, [name=umbrella_1, class=umbrella]).
legal(o_umbrella, name, one_of([umbrella_1, umbrella_2, golf_umbrella_1])).
frame(o_newspaper, object, [name=newspaper_1, class=newspaper]).
legal(o_newspaper, name, one_of([newspaper_1, newspaper_2])).
frame(o_brochure, object, [name=city_guide_1, class=brochure]).
legal(o_brochure, name, one_of([city_guide_1, spa_leaflet_1, tour_leaflet_1])).
frame(o_potted_palm, object, [name=palm_1, class=potted_plant]).
legal(o_potted_palm, name, one_of([palm_1, palm_2, fern_1])).
frame(o_reception_bell, object, [name=bell_1, class=reception_bell]).
frame(o_coat, object, [name=coat_1, class=coat]).
legal(o_coat, name, one_of([coat_1, coat_2, raincoat_1])).
frame(o_menu, object, [name=menu_1, class=menu]).
legal(o_menu, name, one_of([menu_1, menu_2, drinks_list_1])).
frame(o_coffee_pot, object, [name=coffee_pot_1, class=coffee_pot]).
legal(o_coffee_pot, name, one_of([coffee_pot_1, coffee_pot_2])).
frame(o_towel, object, [name=towel_1, class=towel]).
legal(o_towel, name, one_of([towel_1, towel_2, bath_mat_1])).
frame(o_dnd_sign, object, [name=dnd_sign_room_7, class=door_sign]).
legal(o_dnd_sign, name, one_of([dnd_sign_room_3, dnd_sign_room_7, dnd_sign_room_12])).
frame(o_ice_bucket, object, [name=ice_bucket_1, class=ice_bucket]).
frame(o_vacuum_cleaner, object, [name=vacuum_1, class=vacuum_cleaner]).
legal(o_vacuum_cleaner, name, one_of([vacuum_1, vacuum_2])).
frame(o_luggage_trolley, object, [name=luggage_trolley_1, class=luggage_trolley]).

% ===========================================================================
% ESL 1: stand-alone events, no connected events
% ===========================================================================

%% sequence fire_safety: [fire_door_propped_open]
sequence(fire_safety, [fire_door_propped_open]).
% a fire door wedged open is a fire risk wherever and whenever it is, and
% whichever door it is (the class)
frame(o_fire_door, object, [name=fire_door_stairwell_1, class=fire_door]).
legal(o_fire_door, name, one_of([fire_door_stairwell_1, fire_door_stairwell_2, fire_door_kitchen,
                                 fire_door_floor_2, fire_door_floor_3])).
frame(o_door_stop, object, [name=door_wedge_1, class=door_stop]).
legal(o_door_stop, name, one_of([door_wedge_1, door_wedge_2, rubber_stop_1])).
frame(p_fire_door_closed, predicate, [name=open, arity=1, arguments=[o_fire_door], negated=true]).
frame(p_fire_door_open, predicate, [name=open, arity=1, arguments=[o_fire_door], negated=false]).
frame(p_fire_door_wedged, predicate, [name=wedged_by, arity=2, arguments=[o_fire_door, o_door_stop],
                                      negated=false]).
frame(a_fire_door_propped_open, action, [name=props_open, preconditions=[p_fire_door_closed],
                                         effects=[p_fire_door_open, p_fire_door_wedged]]).
frame(t_fire_door_propped_open, time, [weekday=wednesday, part_of_day=afternoon, hour=15]).
frame(fire_door_propped_open, event,
      [action=a_fire_door_propped_open, end_time=t_fire_door_propped_open, end_location=la_stairwell,
       other_information=[o_vacuum_cleaner, o_towel]]).
policy(fire_door_propped_open, if([], no_match, [if([match(action)], match, [])])).
event_type(fire_door_propped_open).

%% sequence late_departure: [guest_checks_out_late]
sequence(late_departure, [guest_checks_out_late]).
% a guest hands in the key card and leaves in the afternoon, after the
% checkout time: a late-checkout charge.  The same action as the morning
% checkout (breakfast_in_bed), one frame, told apart by the part of the day
frame(p_guest_in_hotel, predicate, [name=inside, arity=2, arguments=[o_guest, o_hotel], negated=false]).
frame(p_guest_not_in_hotel, predicate, [name=inside, arity=2, arguments=[o_guest, o_hotel], negated=true]).
frame(p_guest_holds_key_card, predicate, [name=holding, arity=2, arguments=[o_guest, o_key_card],
                                          negated=false]).
frame(p_key_card_on_rack, predicate, [name=on, arity=2, arguments=[o_key_card, o_key_rack], negated=false]).
frame(a_guest_checks_out, action, [name=checks_out, preconditions=[p_guest_in_hotel, p_guest_holds_key_card],
                                   effects=[p_guest_not_in_hotel, p_key_card_on_rack]]).
frame(t_guest_checks_out_late, time, [weekday=sunday, part_of_day=afternoon, hour=14]).
policy(t_guest_checks_out_late, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(guest_checks_out_late, event,
      [action=a_guest_checks_out, end_time=t_guest_checks_out_late, end_location=la_reception,
       other_information=[o_umbrella, o_reception_bell, o_brochure]]).
policy(guest_checks_out_late, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(guest_checks_out_late).

%% sequence bar_tab: [bar_drink_served]
sequence(bar_tab, [bar_drink_served]).
% the robot serves a guest a drink and puts it on the room's bill, in bar
% hours: any evening, or on a Saturday at any time (the bar opens at noon
% for the weekend): two rules that conclude match.  Who, which drink and
% where it is carried to do not matter
frame(o_drink, object, [name=glass_of_wine_1, class=drink]).
legal(o_drink, name, one_of([glass_of_wine_1, pint_of_ale_1, gin_and_tonic_1, whisky_1, lemonade_1])).
frame(o_bar_counter, object, [name=bar_counter_1, class=bar_counter]).
frame(o_room_bill, object, [name=bill_room_7, class=room_bill]).
legal(o_room_bill, name, one_of([bill_room_1, bill_room_3, bill_room_5, bill_room_7, bill_room_9,
                                 bill_room_12])).
frame(p_drink_on_counter, predicate, [name=on, arity=2, arguments=[o_drink, o_bar_counter], negated=false]).
frame(p_guest_holds_drink, predicate, [name=holding, arity=2, arguments=[o_guest, o_drink], negated=false]).
frame(p_drink_on_bill, predicate, [name=charged_to, arity=2, arguments=[o_drink, o_room_bill],
                                   negated=false]).
frame(a_bar_drink_served, action, [name=serves, preconditions=[p_drink_on_counter],
                                   effects=[p_guest_holds_drink, p_drink_on_bill]]).
frame(t_bar_drink_served, time, [weekday=saturday, part_of_day=evening, hour=20]).
policy(t_bar_drink_served,
       if([], no_match, [ if([match(part_of_day)], match, []),
                          if([match(weekday)], match, []) ])).
frame(bar_drink_served, event,
      [action=a_bar_drink_served, end_time=t_bar_drink_served, end_location=la_bar,
       other_information=[o_ice_bucket, o_menu, o_newspaper]]).
policy(bar_drink_served, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(bar_drink_served).

% ===========================================================================
% ESL 2
% ===========================================================================

%% sequence regular_arrival: [lindqvist_checks_in, luggage_carried_to_room]
sequence(regular_arrival, [lindqvist_checks_in, luggage_carried_to_room]).
% Ms Lindqvist, a regular, checks in and takes a room's key card from the
% rack (whenever she arrives, whichever room); Mr Okafor's arrival
% (lift_trouble) is the same action by another guest of the class
frame(p_lindqvist_not_in_hotel, predicate, [name=inside, arity=2, arguments=[o_lindqvist, o_hotel],
                                            negated=true]).
frame(p_lindqvist_in_hotel, predicate, [name=inside, arity=2, arguments=[o_lindqvist, o_hotel],
                                        negated=false]).
frame(p_lindqvist_holds_key_card, predicate, [name=holding, arity=2, arguments=[o_lindqvist, o_key_card],
                                              negated=false]).
frame(a_lindqvist_checks_in, action, [name=checks_in,
                                      preconditions=[p_lindqvist_not_in_hotel, p_key_card_on_rack],
                                      effects=[p_lindqvist_in_hotel, p_lindqvist_holds_key_card]]).
frame(t_lindqvist_checks_in, time, [weekday=friday, part_of_day=afternoon, hour=16]).
frame(lindqvist_checks_in, event,
      [action=a_lindqvist_checks_in, end_time=t_lindqvist_checks_in, end_location=la_reception,
       other_information=[o_coat, o_umbrella, o_potted_palm]]).
policy(lindqvist_checks_in, if([], no_match, [if([match(action)], match, [])])).
event_type(lindqvist_checks_in).

% the porter robot carries two suitcases from the lobby up to the guest's
% room (which suitcases, which room: only that two go up)
frame(o_suitcase_a, object, [name=suitcase_1, class=suitcase]).
legal(o_suitcase_a, name, one_of([suitcase_1, suitcase_2, suitcase_3])).
frame(o_suitcase_b, object, [name=suitcase_4, class=suitcase]).
legal(o_suitcase_b, name, one_of([suitcase_4, suitcase_5, suitcase_6])).
frame(p_suitcase_a_in_lobby, predicate, [name=inside, arity=2, arguments=[o_suitcase_a, o_lobby],
                                         negated=false]).
frame(p_suitcase_b_in_lobby, predicate, [name=inside, arity=2, arguments=[o_suitcase_b, o_lobby],
                                         negated=false]).
frame(p_suitcase_a_in_room, predicate, [name=inside, arity=2, arguments=[o_suitcase_a, o_guest_room],
                                        negated=false]).
frame(p_suitcase_b_in_room, predicate, [name=inside, arity=2, arguments=[o_suitcase_b, o_guest_room],
                                        negated=false]).
frame(a_luggage_carried_to_room, action, [name=carries,
                                          preconditions=[p_suitcase_a_in_lobby, p_suitcase_b_in_lobby],
                                          effects=[p_suitcase_a_in_room, p_suitcase_b_in_room]]).
frame(t_luggage_carried_to_room, time, [weekday=friday, part_of_day=afternoon, hour=16]).
frame(ce_luggage_carried_to_room_after_lindqvist_checks_in, connected_event,
      [event=lindqvist_checks_in, temporal_relation=tr_met_by]).
frame(luggage_carried_to_room, event,
      [action=a_luggage_carried_to_room, end_time=t_luggage_carried_to_room, end_location=la_corridor,
       other_information=[o_luggage_trolley, o_coat],
       connected_events=[ce_luggage_carried_to_room_after_lindqvist_checks_in]]).
policy(luggage_carried_to_room, if([], no_match, [if([match(action)], match, [])])).
event_type(luggage_carried_to_room).

%% sequence breakfast_in_bed: [breakfast_in_room, guest_checks_out]
sequence(breakfast_in_bed, [breakfast_in_room, guest_checks_out]).
% two plates carried from the breakfast trolley to a table in a guest's
% room (room service: a tray charge, a tray to collect); the same action
% in the breakfast room (breakfast_fall) is another matter
frame(o_plate_a, object, [name=plate_1, class=plate]).
legal(o_plate_a, name, one_of([plate_1, plate_2, plate_3])).
frame(o_plate_b, object, [name=plate_4, class=plate]).
legal(o_plate_b, name, one_of([plate_4, plate_5, plate_6])).
frame(o_breakfast_trolley, object, [name=breakfast_trolley_1, class=breakfast_trolley]).
legal(o_breakfast_trolley, name, one_of([breakfast_trolley_1, breakfast_trolley_2])).
frame(p_plate_a_on_trolley, predicate, [name=on, arity=2, arguments=[o_plate_a, o_breakfast_trolley],
                                        negated=false]).
frame(p_plate_b_on_trolley, predicate, [name=on, arity=2, arguments=[o_plate_b, o_breakfast_trolley],
                                        negated=false]).
frame(p_plate_a_on_table, predicate, [name=on, arity=2, arguments=[o_plate_a, o_table], negated=false]).
frame(p_plate_b_on_table, predicate, [name=on, arity=2, arguments=[o_plate_b, o_table], negated=false]).
frame(a_serve_breakfast, action, [name=serves, preconditions=[p_plate_a_on_trolley, p_plate_b_on_trolley],
                                  effects=[p_plate_a_on_table, p_plate_b_on_table]]).
frame(t_breakfast_in_room, time, [weekday=saturday, part_of_day=morning, hour=8]).
frame(breakfast_in_room, event,
      [action=a_serve_breakfast, end_time=t_breakfast_in_room, end_location=l_guest_room,
       other_information=[o_dnd_sign, o_newspaper, o_coffee_pot]]).
policy(breakfast_in_room, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(breakfast_in_room).

% a guest checks out in the morning, in time (the same action as
% guest_checks_out_late)
frame(t_guest_checks_out, time, [weekday=saturday, part_of_day=morning, hour=10]).
policy(t_guest_checks_out, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(ce_guest_checks_out_after_breakfast_in_room, connected_event,
      [event=breakfast_in_room, temporal_relation=tr_preceded_by]).
frame(guest_checks_out, event,
      [action=a_guest_checks_out, end_time=t_guest_checks_out, end_location=la_reception,
       other_information=[o_brochure, o_reception_bell],
       connected_events=[ce_guest_checks_out_after_breakfast_in_room]]).
policy(guest_checks_out, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(guest_checks_out).

%% sequence key_card_missing: [master_key_card_lost, duty_manager_called]
sequence(key_card_missing, [master_key_card_lost, duty_manager_called]).
% the master key card is gone from a housekeeping trolley: that card (its
% name) matters, it opens every room; which trolley, where, when do not
frame(o_master_key, object, [name=master_key_1, class=key_card]).
policy(o_master_key, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_master_key, name, one_of([master_key_1, key_card_room_1, key_card_room_3, key_card_room_5,
                                  key_card_room_7, key_card_room_9, key_card_room_12])).
frame(o_housekeeping_trolley, object, [name=housekeeping_trolley_1, class=housekeeping_trolley]).
legal(o_housekeeping_trolley, name, one_of([housekeeping_trolley_1, housekeeping_trolley_2])).
frame(p_master_key_on_trolley, predicate, [name=on, arity=2, arguments=[o_master_key, o_housekeeping_trolley],
                                           negated=false]).
frame(p_master_key_not_on_trolley, predicate, [name=on, arity=2,
                                               arguments=[o_master_key, o_housekeeping_trolley],
                                               negated=true]).
frame(p_master_key_missing, predicate, [name=missing, arity=1, arguments=[o_master_key], negated=false]).
frame(a_master_key_card_lost, action, [name=goes_missing, preconditions=[p_master_key_on_trolley],
                                       effects=[p_master_key_not_on_trolley, p_master_key_missing]]).
frame(t_master_key_card_lost, time, [weekday=monday, part_of_day=morning, hour=11]).
frame(master_key_card_lost, event,
      [action=a_master_key_card_lost, end_time=t_master_key_card_lost, end_location=la_corridor,
       other_information=[o_vacuum_cleaner, o_towel, o_dnd_sign]]).
policy(master_key_card_lost, if([], no_match, [if([match(action)], match, [])])).
event_type(master_key_card_lost).

% the robot calls the duty manager (whoever is on shift): after a lost
% master key, a guest's fall (breakfast_fall) or a stuck lift
% (lift_trouble); a call for anything else is not this
frame(p_duty_manager_not_informed, predicate, [name=informed, arity=1, arguments=[o_duty_manager],
                                               negated=true]).
frame(p_duty_manager_informed, predicate, [name=informed, arity=1, arguments=[o_duty_manager],
                                           negated=false]).
frame(a_duty_manager_called, action, [name=calls, preconditions=[p_duty_manager_not_informed],
                                      effects=[p_duty_manager_informed]]).
frame(t_duty_manager_called, time, [weekday=monday, part_of_day=morning, hour=11]).
frame(ce_duty_manager_called_after_master_key_card_lost, connected_event,
      [event=master_key_card_lost, temporal_relation=tr_preceded_by]).
frame(ce_duty_manager_called_after_guest_falls, connected_event,
      [event=guest_falls, temporal_relation=tr_met_by]).
frame(ce_duty_manager_called_after_lift_stops_between_floors, connected_event,
      [event=lift_stops_between_floors, temporal_relation=tr_met_by]).
frame(duty_manager_called, event,
      [action=a_duty_manager_called, end_time=t_duty_manager_called, end_location=la_reception,
       other_information=[o_reception_bell],
       connected_events=[ce_duty_manager_called_after_master_key_card_lost,
                         ce_duty_manager_called_after_guest_falls,
                         ce_duty_manager_called_after_lift_stops_between_floors]]).
policy(duty_manager_called, if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(duty_manager_called).

% ===========================================================================
% ESL 3
% ===========================================================================

%% sequence breakfast_fall: [breakfast_served, guest_falls, duty_manager_called]
sequence(breakfast_fall, [breakfast_served, guest_falls, duty_manager_called]).
% breakfast in the breakfast room: the same two plates' action as
% breakfast_in_room, told apart by the room
frame(t_breakfast_served, time, [weekday=sunday, part_of_day=morning, hour=9]).
frame(breakfast_served, event,
      [action=a_serve_breakfast, end_time=t_breakfast_served, end_location=l_breakfast_room,
       other_information=[o_coffee_pot, o_newspaper, o_menu]]).
policy(breakfast_served, if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(breakfast_served).

% a guest falls (who, where, when do not matter: a guest fell)
frame(o_floor, object, [name=breakfast_room_floor, class=floor]).
legal(o_floor, name, one_of([breakfast_room_floor, lobby_floor, corridor_floor_2, stairs_floor_1])).
frame(p_guest_standing, predicate, [name=standing, arity=1, arguments=[o_guest], negated=false]).
frame(p_guest_not_standing, predicate, [name=standing, arity=1, arguments=[o_guest], negated=true]).
frame(p_guest_on_floor, predicate, [name=on, arity=2, arguments=[o_guest, o_floor], negated=false]).
frame(a_guest_falls, action, [name=falls, preconditions=[p_guest_standing],
                              effects=[p_guest_not_standing, p_guest_on_floor]]).
frame(t_guest_falls, time, [weekday=sunday, part_of_day=morning, hour=9]).
frame(ce_guest_falls_after_breakfast_served, connected_event,
      [event=breakfast_served, temporal_relation=tr_preceded_by]).
frame(guest_falls, event,
      [action=a_guest_falls, end_time=t_guest_falls, end_location=la_breakfast_room,
       other_information=[o_coffee_pot, o_coat],
       connected_events=[ce_guest_falls_after_breakfast_served]]).
policy(guest_falls, if([], no_match, [if([match(action)], match, [])])).
event_type(guest_falls).

%% sequence lift_trouble: [okafor_checks_in, lift_stops_between_floors, duty_manager_called]
sequence(lift_trouble, [okafor_checks_in, lift_stops_between_floors, duty_manager_called]).
% Mr Okafor, the other regular, checks in: lindqvist_checks_in's action by
% another guest of the class
frame(p_okafor_not_in_hotel, predicate, [name=inside, arity=2, arguments=[o_okafor, o_hotel],
                                         negated=true]).
frame(p_okafor_in_hotel, predicate, [name=inside, arity=2, arguments=[o_okafor, o_hotel], negated=false]).
frame(p_okafor_holds_key_card, predicate, [name=holding, arity=2, arguments=[o_okafor, o_key_card],
                                           negated=false]).
frame(a_okafor_checks_in, action, [name=checks_in,
                                   preconditions=[p_okafor_not_in_hotel, p_key_card_on_rack],
                                   effects=[p_okafor_in_hotel, p_okafor_holds_key_card]]).
frame(t_okafor_checks_in, time, [weekday=tuesday, part_of_day=evening, hour=19]).
frame(okafor_checks_in, event,
      [action=a_okafor_checks_in, end_time=t_okafor_checks_in, end_location=la_reception,
       other_information=[o_umbrella, o_brochure]]).
policy(okafor_checks_in, if([], no_match, [if([match(action)], match, [])])).
event_type(okafor_checks_in).

% the lift stops between two floors with a guest inside (which lift, which
% floors, who: any; it is stuck)
frame(o_lift, object, [name=lift_1, class=lift]).
legal(o_lift, name, one_of([lift_1, service_lift_1])).
frame(o_floor_below, object, [name=floor_1, class=floor]).
legal(o_floor_below, name, one_of([ground_floor, floor_1, floor_2])).
frame(o_floor_above, object, [name=floor_2, class=floor]).
legal(o_floor_above, name, one_of([floor_1, floor_2, floor_3])).
frame(p_lift_moving, predicate, [name=moving, arity=1, arguments=[o_lift], negated=false]).
frame(p_lift_not_moving, predicate, [name=moving, arity=1, arguments=[o_lift], negated=true]).
frame(p_guest_in_lift, predicate, [name=inside, arity=2, arguments=[o_guest, o_lift], negated=false]).
frame(p_lift_between_floors, predicate, [name=between, arity=3,
                                         arguments=[o_lift, o_floor_below, o_floor_above], negated=false]).
frame(a_lift_stops_between_floors, action, [name=stops, preconditions=[p_lift_moving, p_guest_in_lift],
                                            effects=[p_lift_not_moving, p_lift_between_floors]]).
frame(t_lift_stops_between_floors, time, [weekday=tuesday, part_of_day=evening, hour=19]).
frame(ce_lift_stops_between_floors_after_okafor_checks_in, connected_event,
      [event=okafor_checks_in, temporal_relation=tr_preceded_by]).
frame(lift_stops_between_floors, event,
      [action=a_lift_stops_between_floors, end_time=t_lift_stops_between_floors,
       end_location=la_lift_lobby, other_information=[o_luggage_trolley, o_potted_palm],
       connected_events=[ce_lift_stops_between_floors_after_okafor_checks_in]]).
policy(lift_stops_between_floors, if([], no_match, [if([match(action)], match, [])])).
event_type(lift_stops_between_floors).
