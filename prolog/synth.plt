% Unit tests of synth.pl: benchmark files and the synthesiser.
%
% Everything, helpers included, lives inside the unit: .plt files are all
% loaded into one module, so definitions outside a unit would clash.

:- begin_tests(synth).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(kb).
:- use_module(frames).
:- use_module(rdr).
:- use_module(matching, [frames_match/4, leaf_paths/3]).
:- use_module(ontology, [ontology_core_file/1]).
:- use_module(synth).

sy_example(File) :-
    ontology_core_file(Core),
    file_directory_name(Core, Dir),
    directory_file_path(Dir, 'benchmark/example.pl', File).

sy_fresh :-
    kb_open_memory([]),
    sy_example(File),
    synth_load(File, _).

% What a policy sees of an instance: its own values, nested frames as
% their own descriptions (names left out: they are fresh each time).
sy_shape(F, Shape) :-
    (   atom(F), frame_kind(F, instance)
    ->  findall(S=VS, ( frame_own_values(F, S, Vs), maplist(sy_shape, Vs, VS) ), Shape)
    ;   is_list(F)
    ->  maplist(sy_shape, F, Shape)
    ;   Shape = F
    ).

sy_rules(G, Rules) :-
    findall(Id-P-C-K, rdr_rule(G, Id, P, C, K), Rules).

test(the_example_loads, [setup(kb_open_memory([])), cleanup(kb_close)]) :-
    sy_example(File),
    synth_load(File, Types),
    Types == [glass_breaks, jack_visits_monday_morning, jack_visits_friday_evening],
    frame_kind(glass_breaks, generic),
    frame_get(glass_breaks, action, a_glass_breaks),
    frame_values(a_glass_breaks, effects, [p_glass_on_floor, p_glass_broken]),
    findall(N-Ts, synth_sequence(N, Ts), Seqs),
    length(Seqs, 3),
    memberchk(glass_accident-[glass_breaks], Seqs).

% splitRule over the whole tree: both alternatives of the Friday evening
% time, the second with its ancestors' conditions (none, under the root)
test(every_match_rule_is_found, [setup(sy_fresh), cleanup(kb_close)]) :-
    synth_match_rules(t_friday_evening, Rules),
    pairs_values(Rules, Conds0),
    maplist(msort, Conds0, Conds),
    Conds == [[match(part_of_day), match(weekday)], [match(hour)]],
    synth_match_rules(t_glass_breaks, []).

test(an_instance_is_of_the_generics_parent, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(1)),
    synth_instance(glass_breaks, [], I),
    frame_parents(I, [event]),
    frame_get(I, action, A),
    frame_kind(A, instance),
    % the rule matches the action: its effects are 1..2 of the generic's
    frame_values(A, effects, Es),
    length(Es, N), between(1, 2, N).

test(the_same_seed_gives_the_same_instances, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(7)),
    findall(S, ( between(1, 5, _), synth_instance(jack_visits_friday_evening, [], I),
                 sy_shape(I, S) ), S1),
    set_random(seed(7)),
    findall(S, ( between(1, 5, _), synth_instance(jack_visits_friday_evening, [], I),
                 sy_shape(I, S) ), S2),
    S1 == S2.

% What the rule does not test is random: the time of a broken glass
test(untested_slots_vary, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(3)),
    findall(D, ( between(1, 30, _), synth_instance(glass_breaks, [], I),
                 frame_get(I, end_time, T), frame_get(T, weekday, D) ), Ds),
    sort(Ds, Distinct),
    length(Distinct, N),
    N >= 4.

% What it tests is kept: Jack, on Monday mornings
test(tested_slots_are_kept, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(3)),
    forall(between(1, 20, _),
           ( synth_instance(jack_visits_monday_morning, [], I),
             frame_get(I, end_time, T),
             frame_get(T, weekday, monday), frame_get(T, part_of_day, morning),
             frame_get(I, action, A), frame_values(A, effects, [P]),
             frame_get(P, arguments, [Who]), frame_get(Who, name, jack) )).

test(accepted_instances_agree_with_the_policies, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(5)),
    Types = [glass_breaks, jack_visits_monday_morning, jack_visits_friday_evening],
    synth_instances(jack_visits_friday_evening, 15, [others(Types)], Is, Rejected),
    length(Is, 15),
    integer(Rejected),
    forall(member(I, Is),
           ( frames_match(jack_visits_friday_evening, I, match, _),
             frames_match(jack_visits_monday_morning, I, no_match, _),
             frames_match(glass_breaks, I, no_match, _) )).

test(a_rejected_instance_leaves_no_frame, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(5)),
    findall(F, frame_kind(F, instance), Before),
    synth_instances(glass_breaks, 1, [others([jack_visits_monday_morning])], [I], _),
    findall(F, frame_kind(F, instance), After),
    subtract(After, Before, New),
    memberchk(I, New),
    % the instance and its nested frames, no more
    length(New, N), N =< 12.

test(policies_are_never_changed, [setup(sy_fresh), cleanup(kb_close)]) :-
    Gs = [glass_breaks, t_friday_evening, o_jack],
    maplist(sy_rules, Gs, Before),
    set_random(seed(11)),
    forall(between(1, 10, _), synth_instance(jack_visits_friday_evening, [], _)),
    synth_instances(glass_breaks, 5, [others([jack_visits_friday_evening])], _, _),
    maplist(sy_rules, Gs, After),
    Before == After.

test(a_noisy_copy_without_stress_is_alike, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(jack_visits_monday_morning, [], I),
    synth_noisy(I, [], C),
    C \== I,
    sy_shape(I, S), sy_shape(C, S).

% With every tested leaf and item stressed, Jack's visit keeps nothing the
% policy tests as it was: it is no Monday morning visit by Jack any more
test(missing_data_breaks_what_the_policy_tests, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(jack_visits_monday_morning, [], I),
    sy_shape(I, Before),
    synth_noisy(I, [missing(1.0)], C),
    sy_shape(I, Before),                    % the instance is left as it was
    frames_match(jack_visits_monday_morning, I, match, _),
    frames_match(jack_visits_monday_morning, C, no_match, _),
    frame_get(C, end_time, T),
    \+ frame_get(T, weekday, monday).

test(distraction_adds_irrelevant_objects, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(glass_breaks, [], I),
    frame_values(I, other_information, []),
    synth_noisy(I, [distraction(0.5)], C),
    frame_values(C, other_information, Os),
    length(Os, N), N > 0,
    forall(member(O, Os), frame_isa(O, object)),
    frames_match(glass_breaks, C, match, _).

% D of distraction adds D times the generic's leaves, in whole objects:
% the objects have that many leaves, and would have too few without the
% last one
test(distraction_adds_a_share_of_the_generics_leaves, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(3)),
    synth_instance(jack_visits_monday_morning, [], I),
    leaf_paths(jack_visits_monday_morning, [], GLs), length(GLs, L),
    K is round(0.9 * L), K > 0,
    synth_noisy(I, [distraction(0.9)], C),
    frame_values(C, other_information, Os),
    maplist([O, N]>>( leaf_paths(O, [], OLs), length(OLs, N0), N is max(N0, 1) ), Os, Ns),
    sum_list(Ns, Added),
    once(append(Firsts, [_], Ns)), sum_list(Firsts, Before),
    Added >= K, Before < K.

% a nested frame the noise leaves as it was is shared with the instance
test(a_noisy_copy_shares_what_it_does_not_change, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(jack_visits_monday_morning, [], I),
    synth_noisy(I, [distraction(0.5)], C),
    frame_get(I, end_time, T), frame_get(C, end_time, T),
    synth_noisy(I, [missing(1.0)], C1),
    frame_get(C1, end_time, T1), T1 \== T.

% the leaves name the weekday through the end time, and a noisy copy with
% distraction has every leaf of the instance and more
test(leaves_are_path_value_texts, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(jack_visits_monday_morning, [], I),
    synth_leaves(I, Ls),
    memberchk('end_time/weekday=monday', Ls),
    synth_noisy(I, [distraction(0.5)], C),
    synth_leaves(C, CLs),
    length(Ls, N), length(CLs, CN), CN > N.

test(leaves_of_no_frame, [setup(sy_fresh), cleanup(kb_close),
                          error(existence_error(frame, no_such_frame))]) :-
    synth_leaves(no_such_frame, _).

% a tested value with no other legal one goes missing: the glass's class
test(a_value_with_no_other_is_missing, [setup(sy_fresh), cleanup(kb_close)]) :-
    set_random(seed(2)),
    synth_instance(glass_breaks, [], I),
    synth_noisy(I, [missing(1.0)], C),
    frame_get(I, action, A), frame_values(A, preconditions, [P]),
    frame_get(P, arguments, [G|_]), frame_get(G, class, glass),
    frame_get(C, action, CA), frame_values(CA, preconditions, CPs),
    forall(( member(CP, CPs), frame_get(CP, arguments, Args), member(X, Args) ),
           \+ frame_own_values(X, class, _)).

test(a_policy_of_another_form_names_its_line, [setup(kb_open_memory([])), cleanup(kb_close),
                                               error(domain_error(benchmark_policy, foo),
                                                     file(_, 2, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, [class=cup]).~npolicy(a, foo).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(a_value_not_slot_eq_value_names_its_line, [setup(kb_open_memory([])), cleanup(kb_close),
                                                error(domain_error(slot_value, class-cup),
                                                      file(_, 1, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, [class-cup]).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(legal_values_of_an_unknown_slot, [setup(kb_open_memory([])), cleanup(kb_close),
                                       error(existence_error(slot, a:colour), file(_, 2, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, [class=cup]).~nlegal(a, colour, one_of([red])).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(stress_is_a_share, [setup(sy_fresh), cleanup(kb_close),
                         error(type_error(between(0.0, 1.0), 2))]) :-
    synth_instance(glass_breaks, [], I),
    synth_noisy(I, [missing(2)], _).

test(a_bad_term_names_its_line, [setup(kb_open_memory([])), cleanup(kb_close),
                                 error(domain_error(ontology_term, frame(x)), file(_, 2, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, []).~nframe(x).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(a_bad_condition_names_its_line, [setup(kb_open_memory([])), cleanup(kb_close),
                                      error(domain_error(benchmark_condition, differs(x)),
                                            file(_, 2, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, [class=cup]).~npolicy(a, if([], no_match, [if([differs(x)], match, [])])).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(a_frame_nested_in_itself_is_refused, [setup(kb_open_memory([])), cleanup(kb_close),
                                            error(domain_error(acyclic_nesting, [a, b, a]),
                                                  file(_, 1, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, action, [effects=[b]]).~nframe(b, predicate, [arguments=[a]]).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(a_sequence_of_unknown_types_is_refused, [setup(kb_open_memory([])), cleanup(kb_close),
                                               error(existence_error(event_type, b),
                                                     file(_, 3, _, _))]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, event, []).~nevent_type(a).~nsequence(s, [a, b]).~n", []),
    close(Out),
    call_cleanup(synth_load(File, _), delete_file(File)).

test(a_failed_load_keeps_nothing, [setup(kb_open_memory([])), cleanup(kb_close)]) :-
    tmp_file_stream(text, File, Out),
    format(Out, "frame(a, object, [class=cup]).~nlegal(a, class, one_of([])).~n", []),
    close(Out),
    call_cleanup(catch(synth_load(File, _), error(E, _), true), delete_file(File)),
    E == domain_error(non_empty_list, []),
    \+ frame_exists(a).

:- end_tests(synth).
