% A workshop robot's benchmark in the format of prolog/synth.pl: 14 event
% types of a robot in a small manufacturing workshop and makerspace (a
% metal shop with lathes and grinders, a wood shop, a tool store, a
% loading bay where timber is delivered, an office with the key cabinet),
% each a generic frame below `event` with the values of a first
% observation (irrelevant ones included), a hand-crafted recall policy
% (thesis 6.2.2.1) and the legal values of the slots the synthesiser
% varies (6.2.2.2), grouped into 8 sequence types:
%
%   ESL   1  2  3
%   seqs  2  4  2      (16 positions for 14 types)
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
% sequences (supervisor_radioed) lists one connected event for each (the
% items of a multivalued slot are alternatives).  Each sequence is a
% comment
%
%   %% sequence NAME: [Type1, Type2, ...]
%
% followed by the same as a term, placed above the types it introduces (a
% type is defined in the first sequence it occurs in; later sequences only
% name it).
%
% The world.  Two machinists of class worker, Amara (a certified turner)
% and Tomasz (an apprentice who may not run the lathe alone), are told
% apart by their names only (o_amara, o_tomasz: the name matters): the
% same action, starting a lathe, is routine for one and a safety matter
% for the other.  The master key of the tool store (o_master_key) is of
% class key like the shutter key and the lockers' keys, but a master key
% not back in the key cabinet at the end of a shift is a security matter;
% the shutter key taken from the same cabinet every morning is not.  Any
% other worker, the shift supervisor on duty, and every other thing (a
% compressor, a drill, a lathe, a spanner, a plywood sheet, a pallet, a
% floor, the coolant) matters by its class, its name varying from one
% observation to the next.  Where an event happens is tested only where
% it matters (grinding in the metal shop or in the wood shop): any other
% location is an la_ROOM frame whose policy never matches, so synthesis
% draws its room from the legal ones; a time the event does not test has
% no policy (the default never matches) for the same reason.
%
% Difficulty.
%   - look-alikes: amara_starts_lathe and tomasz_starts_lathe (the same
%     action by two workers of one class: who); shutter_opened and
%     shutter_opened_at_night (one action, one frame, told apart by the
%     part of the day: when); metal_ground_in_metal_shop and
%     metal_ground_in_wood_shop (one action, told apart by the room the
%     sparks fly in: where);
%   - alternatives: the compressor is left running unattended at night, or
%     on a Sunday at any time, when the workshop is shut (two rules that
%     conclude match); the shift supervisor is radioed after the
%     apprentice starts a lathe, after the master key is not returned, or
%     after a drill goes missing (three connected events);
%   - list slots with two like items: two plywood sheets carried from the
%     delivery pallet to the timber rack; two spanners hung back on the
%     shadow board;
%   - names that vary where only the class matters: the worker who leaves
%     the compressor running, grinds or opens the shutter, the supervisor,
%     the compressor, drill, lathe, grinder, steel bar, vice, spanners,
%     sheets, pallet, floor, coolant, the shutter and its key, and every
%     distraction;
%   - identity that matters: the two machinists, and the master key.
%
% Frame names: o_ objects, p_ predicates, a_ actions, t_ times, l_ and la_
% locations, tr_ temporal relations, ce_ connected events; an event type
% is named for what happened.  No plain value is the name of a frame.

% -- legal values shared by every type ------------------------------------

legal(time, weekday, one_of([monday, tuesday, wednesday, thursday, friday, saturday, sunday])).
legal(time, part_of_day, one_of([morning, afternoon, evening, night])).
legal(time, hour, between(0, 23)).
legal(location, room_name, one_of([metal_shop, wood_shop, laser_room, paint_booth, tool_store,
                                   loading_bay, timber_store, office, canteen, corridor])).
legal(temporal_relation, relation, one_of([preceded_by, met_by, overlapped_by, during, finishes])).

% -- temporal relations ----------------------------------------------------

frame(tr_met_by, temporal_relation, [relation=met_by]).
frame(tr_preceded_by, temporal_relation, [relation=preceded_by]).

% -- locations --------------------------------------------------------------

% tested by an event's policy: the default policy, match(room_name)
frame(l_metal_shop, location, [room_name=metal_shop]).
frame(l_wood_shop, location, [room_name=wood_shop]).

% where it happened, not tested: a policy that never matches
frame(la_metal_shop, location, [room_name=metal_shop]).
policy(la_metal_shop, if([], no_match, [])).
frame(la_tool_store, location, [room_name=tool_store]).
policy(la_tool_store, if([], no_match, [])).
frame(la_loading_bay, location, [room_name=loading_bay]).
policy(la_loading_bay, if([], no_match, [])).
frame(la_timber_store, location, [room_name=timber_store]).
policy(la_timber_store, if([], no_match, [])).
frame(la_office, location, [room_name=office]).
policy(la_office, if([], no_match, [])).
frame(la_corridor, location, [room_name=corridor]).
policy(la_corridor, if([], no_match, [])).

% -- the people ---------------------------------------------------------------

% two machinists of one class: who it is matters (the name)
frame(o_amara, object, [name=amara, class=worker]).
policy(o_amara, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_amara, name, one_of([amara, tomasz, kofi, lena, ravi, ingrid])).
frame(o_tomasz, object, [name=tomasz, class=worker]).
policy(o_tomasz, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_tomasz, name, one_of([amara, tomasz, kofi, lena, ravi, ingrid])).

% any worker (who leaves the compressor on, grinds, opens the shutter): the class
frame(o_worker, object, [name=kofi, class=worker]).
legal(o_worker, name, one_of([amara, tomasz, kofi, lena, ravi, ingrid])).

% whoever is the shift supervisor on duty: the class
frame(o_supervisor, object, [name=grace, class=shift_supervisor]).
legal(o_supervisor, name, one_of([grace, declan, mei, olu])).

% -- places and fixtures ------------------------------------------------------

frame(o_workshop, object, [name=foundry_lane_workshop, class=workshop]).
frame(o_tool_store, object, [name=tool_store_1, class=tool_store]).
frame(o_key_cabinet, object, [name=key_cabinet_office, class=key_cabinet]).
frame(o_workbench, object, [name=bench_3, class=workbench]).
legal(o_workbench, name, one_of([bench_1, bench_2, bench_3, bench_4, fitting_bench_1])).
frame(o_shadow_board, object, [name=shadow_board_metal_shop, class=shadow_board]).
legal(o_shadow_board, name, one_of([shadow_board_metal_shop, shadow_board_wood_shop])).
frame(o_vice, object, [name=vice_2, class=vice]).
legal(o_vice, name, one_of([vice_1, vice_2, vice_3, pipe_vice_1])).
frame(o_floor, object, [name=metal_shop_floor, class=floor]).
legal(o_floor, name, one_of([metal_shop_floor, wood_shop_floor, loading_bay_floor, corridor_floor])).

% -- distractions: things a first observation saw that do not matter ---------

frame(o_safety_goggles, object, [name=goggles_1, class=safety_goggles]).
legal(o_safety_goggles, name, one_of([goggles_1, goggles_2, face_shield_1])).
frame(o_ear_defenders, object, [name=ear_defenders_1, class=ear_defenders]).
legal(o_ear_defenders, name, one_of([ear_defenders_1, ear_defenders_2])).
frame(o_radio, object, [name=workshop_radio, class=radio]).
frame(o_mug, object, [name=mug_1, class=mug]).
legal(o_mug, name, one_of([mug_1, mug_2, flask_1])).
frame(o_broom, object, [name=broom_1, class=broom]).
legal(o_broom, name, one_of([broom_1, broom_2, dustpan_1])).
frame(o_sawhorse, object, [name=sawhorse_1, class=sawhorse]).
legal(o_sawhorse, name, one_of([sawhorse_1, sawhorse_2])).
frame(o_tape_measure, object, [name=tape_measure_1, class=tape_measure]).
legal(o_tape_measure, name, one_of([tape_measure_1, tape_measure_2, steel_rule_1])).
frame(o_offcut, object, [name=oak_offcut_1, class=timber_offcut]).
legal(o_offcut, name, one_of([oak_offcut_1, pine_offcut_1, mdf_offcut_1])).
frame(o_extension_lead, object, [name=extension_lead_1, class=extension_lead]).
legal(o_extension_lead, name, one_of([extension_lead_1, extension_lead_2, cable_reel_1])).
frame(o_clipboard, object, [name=job_sheets_1, class=clipboard]).
frame(o_hi_vis_vest, object, [name=hi_vis_vest_1, class=hi_vis_vest]).
legal(o_hi_vis_vest, name, one_of([hi_vis_vest_1, hi_vis_vest_2, hi_vis_vest_3])).
frame(o_dust_mask, object, [name=dust_mask_1, class=dust_mask]).
frame(o_delivery_note, object, [name=delivery_note_1, class=delivery_note]).
legal(o_delivery_note, name, one_of([delivery_note_1, delivery_note_2, invoice_1])).
% a locker's key lying about: of class key, like the master key
frame(o_locker_key, object, [name=locker_key_4, class=key]).
legal(o_locker_key, name, one_of([locker_key_1, locker_key_2, locker_key_3, locker_key_4,
                                  locker_key_5])).

% ===========================================================================
% ESL 1: stand-alone events, no connected events
% ===========================================================================

%% sequence after_hours: [compressor_left_on]
sequence(after_hours, [compressor_left_on]).
% the last worker leaves the workshop with an air compressor still
% running: at night, or on a Sunday at any time, when the workshop is shut
% (two rules that conclude match).  Which compressor, who left, where the
% robot found it do not matter
frame(o_compressor, object, [name=compressor_1, class=air_compressor]).
legal(o_compressor, name, one_of([compressor_1, compressor_2, spray_booth_compressor])).
frame(p_compressor_running, predicate, [name=running, arity=1, arguments=[o_compressor], negated=false]).
frame(p_worker_in_workshop, predicate, [name=inside, arity=2, arguments=[o_worker, o_workshop],
                                        negated=false]).
frame(p_worker_not_in_workshop, predicate, [name=inside, arity=2, arguments=[o_worker, o_workshop],
                                            negated=true]).
frame(p_compressor_unattended, predicate, [name=unattended, arity=1, arguments=[o_compressor],
                                           negated=false]).
frame(a_compressor_left_on, action, [name=leaves_running,
                                     preconditions=[p_compressor_running, p_worker_in_workshop],
                                     effects=[p_worker_not_in_workshop, p_compressor_unattended]]).
frame(t_compressor_left_on, time, [weekday=sunday, part_of_day=night, hour=23]).
policy(t_compressor_left_on,
       if([], no_match, [ if([match(part_of_day)], match, []),
                          if([match(weekday)], match, []) ])).
frame(compressor_left_on, event,
      [action=a_compressor_left_on, end_time=t_compressor_left_on, end_location=la_metal_shop,
       other_information=[o_extension_lead, o_radio, o_mug]]).
policy(compressor_left_on, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(compressor_left_on).

%% sequence spark_hazard: [metal_ground_in_wood_shop]
sequence(spark_hazard, [metal_ground_in_wood_shop]).
% a worker grinds a steel bar held in a vice with an angle grinder in the
% wood shop: sparks among the sawdust, a fire risk.  The same action in
% the metal shop (grinding_job) is routine: told apart by the room.  Who,
% which grinder, bar and vice, when: any
frame(o_grinder, object, [name=angle_grinder_1, class=angle_grinder]).
legal(o_grinder, name, one_of([angle_grinder_1, angle_grinder_2, cordless_grinder_1])).
frame(o_steel_bar, object, [name=steel_bar_1, class=steel_bar]).
legal(o_steel_bar, name, one_of([steel_bar_1, steel_bar_2, box_section_1, angle_iron_1])).
frame(p_worker_holds_grinder, predicate, [name=holding, arity=2, arguments=[o_worker, o_grinder],
                                          negated=false]).
frame(p_bar_in_vice, predicate, [name=clamped_in, arity=2, arguments=[o_steel_bar, o_vice],
                                 negated=false]).
frame(p_bar_deburred, predicate, [name=deburred, arity=1, arguments=[o_steel_bar], negated=false]).
frame(p_grinder_throws_sparks, predicate, [name=throws_sparks, arity=1, arguments=[o_grinder],
                                           negated=false]).
frame(a_grind_metal, action, [name=grinds, preconditions=[p_worker_holds_grinder, p_bar_in_vice],
                              effects=[p_bar_deburred, p_grinder_throws_sparks]]).
frame(t_metal_ground_in_wood_shop, time, [weekday=thursday, part_of_day=afternoon, hour=14]).
frame(metal_ground_in_wood_shop, event,
      [action=a_grind_metal, end_time=t_metal_ground_in_wood_shop, end_location=l_wood_shop,
       other_information=[o_sawhorse, o_offcut, o_dust_mask]]).
policy(metal_ground_in_wood_shop,
       if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(metal_ground_in_wood_shop).

% ===========================================================================
% ESL 2
% ===========================================================================

%% sequence morning_delivery: [shutter_opened, plywood_carried_to_rack]
sequence(morning_delivery, [shutter_opened, plywood_carried_to_rack]).
% in the morning a worker takes the shutter key from the key cabinet and
% opens the loading bay's roller shutter for the day's deliveries; the
% same action at night (break_in) is an intrusion: told apart by the part
% of the day.  Who, which shutter and key (any key of class key), which
% weekday: any
frame(o_shutter, object, [name=bay_shutter_1, class=roller_shutter]).
legal(o_shutter, name, one_of([bay_shutter_1, bay_shutter_2])).
frame(o_shutter_key, object, [name=shutter_key_1, class=key]).
legal(o_shutter_key, name, one_of([shutter_key_1, shutter_key_2, shutter_key_spare])).
frame(p_shutter_closed, predicate, [name=open, arity=1, arguments=[o_shutter], negated=true]).
frame(p_shutter_open, predicate, [name=open, arity=1, arguments=[o_shutter], negated=false]).
frame(p_shutter_key_in_cabinet, predicate, [name=hanging_in, arity=2,
                                            arguments=[o_shutter_key, o_key_cabinet], negated=false]).
frame(p_worker_holds_shutter_key, predicate, [name=holding, arity=2, arguments=[o_worker, o_shutter_key],
                                              negated=false]).
frame(a_shutter_opened, action, [name=opens, preconditions=[p_shutter_closed, p_shutter_key_in_cabinet],
                                 effects=[p_shutter_open, p_worker_holds_shutter_key]]).
frame(t_shutter_opened, time, [weekday=tuesday, part_of_day=morning, hour=7]).
policy(t_shutter_opened, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(shutter_opened, event,
      [action=a_shutter_opened, end_time=t_shutter_opened, end_location=la_loading_bay,
       other_information=[o_hi_vis_vest, o_mug, o_delivery_note]]).
policy(shutter_opened, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(shutter_opened).

% the robot carries two plywood sheets from the delivery pallet to the
% timber rack (which sheets, which pallet, which rack: only that two go)
frame(o_sheet_a, object, [name=ply_sheet_1, class=plywood_sheet]).
legal(o_sheet_a, name, one_of([ply_sheet_1, ply_sheet_2, ply_sheet_3])).
frame(o_sheet_b, object, [name=ply_sheet_4, class=plywood_sheet]).
legal(o_sheet_b, name, one_of([ply_sheet_4, ply_sheet_5, ply_sheet_6])).
frame(o_pallet, object, [name=pallet_1, class=pallet]).
legal(o_pallet, name, one_of([pallet_1, pallet_2, pallet_3])).
frame(o_timber_rack, object, [name=timber_rack_1, class=timber_rack]).
legal(o_timber_rack, name, one_of([timber_rack_1, timber_rack_2, offcut_rack_1])).
frame(p_sheet_a_on_pallet, predicate, [name=on, arity=2, arguments=[o_sheet_a, o_pallet], negated=false]).
frame(p_sheet_b_on_pallet, predicate, [name=on, arity=2, arguments=[o_sheet_b, o_pallet], negated=false]).
frame(p_sheet_a_on_rack, predicate, [name=on, arity=2, arguments=[o_sheet_a, o_timber_rack],
                                     negated=false]).
frame(p_sheet_b_on_rack, predicate, [name=on, arity=2, arguments=[o_sheet_b, o_timber_rack],
                                     negated=false]).
frame(a_plywood_carried_to_rack, action, [name=carries,
                                          preconditions=[p_sheet_a_on_pallet, p_sheet_b_on_pallet],
                                          effects=[p_sheet_a_on_rack, p_sheet_b_on_rack]]).
frame(t_plywood_carried_to_rack, time, [weekday=tuesday, part_of_day=morning, hour=8]).
frame(ce_plywood_carried_to_rack_after_shutter_opened, connected_event,
      [event=shutter_opened, temporal_relation=tr_preceded_by]).
frame(plywood_carried_to_rack, event,
      [action=a_plywood_carried_to_rack, start_location=la_loading_bay,
       end_time=t_plywood_carried_to_rack, end_location=la_timber_store,
       other_information=[o_delivery_note, o_tape_measure],
       connected_events=[ce_plywood_carried_to_rack_after_shutter_opened]]).
policy(plywood_carried_to_rack, if([], no_match, [if([match(action)], match, [])])).
event_type(plywood_carried_to_rack).

%% sequence apprentice_on_lathe: [tomasz_starts_lathe, supervisor_radioed]
sequence(apprentice_on_lathe, [tomasz_starts_lathe, supervisor_radioed]).
% Tomasz, the apprentice, steps up to a stopped lathe, signs its log and
% starts it (whichever lathe, whenever); Amara's start (lathe_spill) is the
% same action by another worker of the class
frame(o_lathe, object, [name=lathe_1, class=lathe]).
legal(o_lathe, name, one_of([lathe_1, lathe_2, centre_lathe_3])).
frame(o_lathe_log, object, [name=lathe_log_1, class=machine_log]).
legal(o_lathe_log, name, one_of([lathe_log_1, lathe_log_2, lathe_log_3])).
frame(p_lathe_stopped, predicate, [name=running, arity=1, arguments=[o_lathe], negated=true]).
frame(p_tomasz_at_lathe, predicate, [name=standing_at, arity=2, arguments=[o_tomasz, o_lathe],
                                     negated=false]).
frame(p_tomasz_operating_lathe, predicate, [name=operating, arity=2, arguments=[o_tomasz, o_lathe],
                                            negated=false]).
frame(p_tomasz_signed_log, predicate, [name=signed, arity=2, arguments=[o_tomasz, o_lathe_log],
                                       negated=false]).
frame(a_tomasz_starts_lathe, action, [name=starts, preconditions=[p_lathe_stopped, p_tomasz_at_lathe],
                                      effects=[p_tomasz_operating_lathe, p_tomasz_signed_log]]).
frame(t_tomasz_starts_lathe, time, [weekday=wednesday, part_of_day=afternoon, hour=15]).
frame(tomasz_starts_lathe, event,
      [action=a_tomasz_starts_lathe, end_time=t_tomasz_starts_lathe, end_location=la_metal_shop,
       other_information=[o_safety_goggles, o_ear_defenders, o_clipboard]]).
policy(tomasz_starts_lathe, if([], no_match, [if([match(action)], match, [])])).
event_type(tomasz_starts_lathe).

% the robot radios the shift supervisor (whoever is on duty) and logs an
% incident: after the apprentice starts a lathe, after the master key is
% not returned (key_check) or after a drill goes missing (break_in); a
% call for anything else is not this
frame(o_incident_book, object, [name=incident_book_1, class=incident_log]).
frame(p_supervisor_not_alerted, predicate, [name=alerted, arity=1, arguments=[o_supervisor],
                                            negated=true]).
frame(p_supervisor_alerted, predicate, [name=alerted, arity=1, arguments=[o_supervisor], negated=false]).
frame(p_incident_logged, predicate, [name=has_new_entry, arity=1, arguments=[o_incident_book],
                                     negated=false]).
frame(a_supervisor_radioed, action, [name=radios, preconditions=[p_supervisor_not_alerted],
                                     effects=[p_supervisor_alerted, p_incident_logged]]).
frame(t_supervisor_radioed, time, [weekday=wednesday, part_of_day=afternoon, hour=15]).
frame(ce_supervisor_radioed_after_tomasz_starts_lathe, connected_event,
      [event=tomasz_starts_lathe, temporal_relation=tr_met_by]).
frame(ce_supervisor_radioed_after_master_key_not_returned, connected_event,
      [event=master_key_not_returned, temporal_relation=tr_preceded_by]).
frame(ce_supervisor_radioed_after_drill_goes_missing, connected_event,
      [event=drill_goes_missing, temporal_relation=tr_met_by]).
frame(supervisor_radioed, event,
      [action=a_supervisor_radioed, end_time=t_supervisor_radioed, end_location=la_corridor,
       other_information=[o_clipboard],
       connected_events=[ce_supervisor_radioed_after_tomasz_starts_lathe,
                         ce_supervisor_radioed_after_master_key_not_returned,
                         ce_supervisor_radioed_after_drill_goes_missing]]).
policy(supervisor_radioed,
       if([], no_match, [if([match(action), match(connected_events)], match, [])])).
event_type(supervisor_radioed).

%% sequence key_check: [master_key_not_returned, supervisor_radioed]
sequence(key_check, [master_key_not_returned, supervisor_radioed]).
% at the end of a shift the tool store's master key is not back on its
% hook in the key cabinet: that key (its name) matters, it opens every
% cupboard of the store; the shutter key, of the same class and taken
% from the same cabinet every morning (shutter_opened), does not.  Where
% and when the robot notices: any
frame(o_master_key, object, [name=master_key_tool_store, class=key]).
policy(o_master_key, if([], no_match, [if([match(name), match(class)], match, [])])).
legal(o_master_key, name, one_of([master_key_tool_store, shutter_key_1, shutter_key_2, shutter_key_spare,
                                  locker_key_1, locker_key_2, locker_key_3, locker_key_4,
                                  locker_key_5])).
frame(p_master_key_in_cabinet, predicate, [name=hanging_in, arity=2,
                                           arguments=[o_master_key, o_key_cabinet], negated=false]).
frame(p_master_key_not_in_cabinet, predicate, [name=hanging_in, arity=2,
                                               arguments=[o_master_key, o_key_cabinet], negated=true]).
frame(p_master_key_missing, predicate, [name=missing, arity=1, arguments=[o_master_key], negated=false]).
frame(a_master_key_not_returned, action, [name=not_returned, preconditions=[p_master_key_in_cabinet],
                                          effects=[p_master_key_not_in_cabinet, p_master_key_missing]]).
frame(t_master_key_not_returned, time, [weekday=friday, part_of_day=evening, hour=18]).
frame(master_key_not_returned, event,
      [action=a_master_key_not_returned, end_time=t_master_key_not_returned, end_location=la_office,
       other_information=[o_locker_key, o_hi_vis_vest, o_mug]]).
policy(master_key_not_returned, if([], no_match, [if([match(action)], match, [])])).
event_type(master_key_not_returned).

%% sequence grinding_job: [metal_ground_in_metal_shop, spanners_hung_back]
sequence(grinding_job, [metal_ground_in_metal_shop, spanners_hung_back]).
% the grinding of spark_hazard, in the metal shop: routine
frame(t_metal_ground_in_metal_shop, time, [weekday=monday, part_of_day=morning, hour=10]).
frame(metal_ground_in_metal_shop, event,
      [action=a_grind_metal, end_time=t_metal_ground_in_metal_shop, end_location=l_metal_shop,
       other_information=[o_safety_goggles, o_broom]]).
policy(metal_ground_in_metal_shop,
       if([], no_match, [if([match(action), match(end_location)], match, [])])).
event_type(metal_ground_in_metal_shop).

% the job done, the robot hangs two spanners from the bench back on the
% shadow board (which spanners, bench, board: only that two go back)
frame(o_spanner_a, object, [name=spanner_10mm, class=spanner]).
legal(o_spanner_a, name, one_of([spanner_8mm, spanner_10mm, spanner_13mm])).
frame(o_spanner_b, object, [name=spanner_17mm, class=spanner]).
legal(o_spanner_b, name, one_of([spanner_17mm, spanner_19mm, adjustable_spanner_1])).
frame(p_spanner_a_on_bench, predicate, [name=on, arity=2, arguments=[o_spanner_a, o_workbench],
                                        negated=false]).
frame(p_spanner_b_on_bench, predicate, [name=on, arity=2, arguments=[o_spanner_b, o_workbench],
                                        negated=false]).
frame(p_spanner_a_on_board, predicate, [name=hanging_on, arity=2, arguments=[o_spanner_a, o_shadow_board],
                                        negated=false]).
frame(p_spanner_b_on_board, predicate, [name=hanging_on, arity=2, arguments=[o_spanner_b, o_shadow_board],
                                        negated=false]).
frame(a_spanners_hung_back, action, [name=hangs_up,
                                     preconditions=[p_spanner_a_on_bench, p_spanner_b_on_bench],
                                     effects=[p_spanner_a_on_board, p_spanner_b_on_board]]).
frame(t_spanners_hung_back, time, [weekday=monday, part_of_day=morning, hour=11]).
frame(ce_spanners_hung_back_after_metal_ground_in_metal_shop, connected_event,
      [event=metal_ground_in_metal_shop, temporal_relation=tr_met_by]).
frame(spanners_hung_back, event,
      [action=a_spanners_hung_back, end_time=t_spanners_hung_back, end_location=la_metal_shop,
       other_information=[o_broom, o_tape_measure, o_radio],
       connected_events=[ce_spanners_hung_back_after_metal_ground_in_metal_shop]]).
policy(spanners_hung_back, if([], no_match, [if([match(action)], match, [])])).
event_type(spanners_hung_back).

% ===========================================================================
% ESL 3
% ===========================================================================

%% sequence break_in: [shutter_opened_at_night, drill_goes_missing, supervisor_radioed]
sequence(break_in, [shutter_opened_at_night, drill_goes_missing, supervisor_radioed]).
% the loading bay's shutter opened at night: shutter_opened's action, one
% frame, told apart by the part of the day
frame(t_shutter_opened_at_night, time, [weekday=saturday, part_of_day=night, hour=2]).
policy(t_shutter_opened_at_night, if([], no_match, [if([match(part_of_day)], match, [])])).
frame(shutter_opened_at_night, event,
      [action=a_shutter_opened, end_time=t_shutter_opened_at_night, end_location=la_loading_bay,
       other_information=[o_pallet, o_broom]]).
policy(shutter_opened_at_night, if([], no_match, [if([match(action), match(end_time)], match, [])])).
event_type(shutter_opened_at_night).

% a drill is gone from the tool store (which drill, when, where the robot
% notices: any; a drill of class drill went missing)
frame(o_drill, object, [name=cordless_drill_2, class=drill]).
legal(o_drill, name, one_of([cordless_drill_1, cordless_drill_2, cordless_drill_3, hammer_drill_1,
                             pillar_drill_chuck_1])).
frame(p_drill_in_store, predicate, [name=inside, arity=2, arguments=[o_drill, o_tool_store],
                                    negated=false]).
frame(p_drill_not_in_store, predicate, [name=inside, arity=2, arguments=[o_drill, o_tool_store],
                                        negated=true]).
frame(p_drill_missing, predicate, [name=missing, arity=1, arguments=[o_drill], negated=false]).
frame(a_drill_goes_missing, action, [name=goes_missing, preconditions=[p_drill_in_store],
                                     effects=[p_drill_not_in_store, p_drill_missing]]).
frame(t_drill_goes_missing, time, [weekday=saturday, part_of_day=night, hour=3]).
frame(ce_drill_goes_missing_after_shutter_opened_at_night, connected_event,
      [event=shutter_opened_at_night, temporal_relation=tr_preceded_by]).
frame(drill_goes_missing, event,
      [action=a_drill_goes_missing, end_time=t_drill_goes_missing, end_location=la_tool_store,
       other_information=[o_extension_lead, o_ear_defenders],
       connected_events=[ce_drill_goes_missing_after_shutter_opened_at_night]]).
policy(drill_goes_missing, if([], no_match, [if([match(action)], match, [])])).
event_type(drill_goes_missing).

%% sequence lathe_spill: [amara_starts_lathe, coolant_spilled, spill_covered]
sequence(lathe_spill, [amara_starts_lathe, coolant_spilled, spill_covered]).
% Amara, the turner, starts a lathe: tomasz_starts_lathe's action by
% another worker of the class
frame(p_amara_at_lathe, predicate, [name=standing_at, arity=2, arguments=[o_amara, o_lathe],
                                    negated=false]).
frame(p_amara_operating_lathe, predicate, [name=operating, arity=2, arguments=[o_amara, o_lathe],
                                           negated=false]).
frame(p_amara_signed_log, predicate, [name=signed, arity=2, arguments=[o_amara, o_lathe_log],
                                      negated=false]).
frame(a_amara_starts_lathe, action, [name=starts, preconditions=[p_lathe_stopped, p_amara_at_lathe],
                                     effects=[p_amara_operating_lathe, p_amara_signed_log]]).
frame(t_amara_starts_lathe, time, [weekday=thursday, part_of_day=morning, hour=9]).
frame(amara_starts_lathe, event,
      [action=a_amara_starts_lathe, end_time=t_amara_starts_lathe, end_location=la_metal_shop,
       other_information=[o_ear_defenders, o_radio]]).
policy(amara_starts_lathe, if([], no_match, [if([match(action)], match, [])])).
event_type(amara_starts_lathe).

% cutting fluid spills from a lathe's sump onto the floor, which turns
% slippery (which fluid, sump, floor, when, where: any)
frame(o_coolant, object, [name=coolant_batch_1, class=cutting_fluid]).
legal(o_coolant, name, one_of([coolant_batch_1, coolant_batch_2, cutting_oil_1])).
frame(o_sump, object, [name=lathe_1_sump, class=coolant_sump]).
legal(o_sump, name, one_of([lathe_1_sump, lathe_2_sump, mill_sump_1])).
frame(p_coolant_in_sump, predicate, [name=inside, arity=2, arguments=[o_coolant, o_sump], negated=false]).
frame(p_coolant_on_floor, predicate, [name=on, arity=2, arguments=[o_coolant, o_floor], negated=false]).
frame(p_floor_slippery, predicate, [name=slippery, arity=1, arguments=[o_floor], negated=false]).
frame(a_coolant_spilled, action, [name=spills, preconditions=[p_coolant_in_sump],
                                  effects=[p_coolant_on_floor, p_floor_slippery]]).
frame(t_coolant_spilled, time, [weekday=thursday, part_of_day=morning, hour=10]).
frame(ce_coolant_spilled_after_amara_starts_lathe, connected_event,
      [event=amara_starts_lathe, temporal_relation=tr_preceded_by]).
frame(coolant_spilled, event,
      [action=a_coolant_spilled, end_time=t_coolant_spilled, end_location=la_metal_shop,
       other_information=[o_safety_goggles, o_offcut],
       connected_events=[ce_coolant_spilled_after_amara_starts_lathe]]).
policy(coolant_spilled, if([], no_match, [if([match(action)], match, [])])).
event_type(coolant_spilled).

% the robot covers the spill with absorbent granules at once: the floor is
% safe again (which granules, which floor: any)
frame(o_absorbent, object, [name=absorbent_bag_1, class=absorbent_granules]).
legal(o_absorbent, name, one_of([absorbent_bag_1, absorbent_bag_2, spill_kit_1])).
frame(p_floor_not_slippery, predicate, [name=slippery, arity=1, arguments=[o_floor], negated=true]).
frame(p_absorbent_on_floor, predicate, [name=on, arity=2, arguments=[o_absorbent, o_floor],
                                        negated=false]).
frame(a_spill_covered, action, [name=covers, preconditions=[p_coolant_on_floor, p_floor_slippery],
                                effects=[p_floor_not_slippery, p_absorbent_on_floor]]).
frame(t_spill_covered_start, time, [weekday=thursday, part_of_day=morning, hour=10]).
frame(t_spill_covered, time, [weekday=thursday, part_of_day=morning, hour=10]).
frame(ce_spill_covered_after_coolant_spilled, connected_event,
      [event=coolant_spilled, temporal_relation=tr_met_by]).
frame(spill_covered, event,
      [action=a_spill_covered, start_time=t_spill_covered_start, end_time=t_spill_covered,
       end_location=la_metal_shop, other_information=[o_broom, o_hi_vis_vest],
       connected_events=[ce_spill_covered_after_coolant_spilled]]).
policy(spill_covered, if([], no_match, [if([match(action)], match, [])])).
event_type(spill_covered).
