:- module(trainer,
          [ train_manual/4              % +Candidate, +Observation, :Ask, -Questions
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ordsets)).
:- use_module(frames).
:- use_module(rdr).
:- use_module(matching).
:- use_module(induction, [affected_cases/3, policy_violations/3]).
:- use_module(journal).

/** <module> Training a recall policy with a person (algorithms 37 to 39)

train_manual(Candidate, Observation, Ask, Questions) trains the policy of
the generic frame Candidate on Observation (an instance) by asking a
trainer, through the closure Ask, called as call(Ask, Question, Answer)
with Answer `yes` or `no`:

  - `same(Candidate, Observation)`: do the two match?  Asked once, at the top.
  - `confirm(rule(Policy, Id), Cases)`: the new rule would change the
    conclusion for these stored cornerstone cases; keep it (`yes`)?
  - `relevant(Frame, Slot, Matches)`: when the policy concluded no_match
    but they match, for each slot that differs (Matches = false): may this
    difference be ignored?  `no` keeps it; when the policy concluded match
    but they do not, for each slot the rule that fired does not test: is
    it relevant (`yes` makes it a condition of the exception)?

Nested frames are trained first (bottom up, as algorithm 37 recurses), on
the frames the two share: the values of single-valued frame slots, and the
items of multivalued ones paired by parent (algorithm 38).  A new rule is
added under the rule that fired, so it is an exception of that rule and an
alternative to its other exceptions (algorithm 24); Questions is the list
of every `relevant` question asked, in order.

Conditions: `match(S)` (the slot matches) and `mismatch(S)` (it does not),
the boolean match values of algorithm 36.
*/

:- meta_predicate
    train_manual(+, +, 2, -).

%!  train_manual(+Candidate, +Observation, :Ask, -Questions) is det.
%
%   See the module documentation.

train_manual(C, O, Ask, Questions) :-
    must_be(atom, C),
    must_be(atom, O),
    call(Ask, same(C, O), A),
    answer(A, Same),
    (   Same == yes -> K = match ; K = no_match ),
    Session = asker(Ask, log([])),
    journal_transaction(train(C, O, K, Session)),
    Session = asker(_, log(Qs0)),
    reverse(Qs0, Questions).

answer(A, A) :- memberchk(A, [yes, no]), !.
answer(A, _) :- domain_error(yes_or_no, A).

train(C, O, K, Ask) :-
    frames_match(C, O, K0, Path),
    (   K0 == K
    ->  true
    ;   K == match
    ->  forall(sub_pair(C, O, SC, SO), train(SC, SO, match, Ask)),
        frames_match(C, O, K1, Path1),
        (   K1 == match
        ->  true
        ;   last(Path1, Last),
            slot_pairs(C, O, Vals),
            include(keep_for_match(C, Ask), Vals, Kept),
            maplist(condition, Kept, Conds),
            add_confirmed(C, Last, Conds, match, O, Ask)
        )
    ;   last(Path, Last),
        policy_of(C, P),
        rdr_rule(P, Last, _, Tested, _),
        slot_pairs(C, O, Vals),
        exclude(tested(Tested), Vals, Untested),
        include(relevant_for_no_match(C, Ask), Untested, Kept),
        maplist(condition, Kept, Conds),
        add_confirmed(C, Last, Conds, no_match, O, Ask)
    ).

% Add the rule; if it changes the conclusion for stored cornerstone cases,
% ask the trainer to confirm, and take it back on `no`.
add_confirmed(_, _, [], _, _, _) :- !.
add_confirmed(C, Parent, Conds, Concl, O, Ask) :-
    own_policy(C),
    affected_cases(C, Conds, Cases),
    policy_violations(C, Cases, Before),
    rdr_add(C, Parent, Conds, Concl, O, Id),
    policy_violations(C, Cases, After),
    ord_subtract(After, Before, Changed),
    (   Changed == []
    ->  true
    ;   ask(Ask, confirm(rule(C, Id), Changed), A), A == yes
    ->  true
    ;   rdr_remove(C, Id)
    ).

% slot_pairs(+C, +O, -Pairs): Slot-Matches for the slots of C with values
slot_pairs(C, O, Pairs) :-
    findall(S, frame_own_values(C, S, _), Ss0),
    sort(Ss0, Ss),
    maplist(slot_value(C, O), Ss, Pairs).

slot_value(C, O, S, S-M) :-
    (   condition_holds(C, O, match(S)) -> M = true ; M = false ).

keep_for_match(C, Ask, S-M) :-
    (   M == true
    ->  true                                 % a matching slot stays
    ;   ask(Ask, relevant(C, S, M), A),
        A == no                              % "may it be ignored?" no: keep
    ).

relevant_for_no_match(C, Ask, S-M) :-
    ask(Ask, relevant(C, S, M), A),
    A == yes.

tested(Tested, S-_) :-
    ( memberchk(match(S), Tested) ; memberchk(mismatch(S), Tested) ), !.

condition(S-true, match(S)).
condition(S-false, mismatch(S)).

% The questions asked are logged in the session term itself (a
% non-backtrackable argument), so they belong to this training only.
ask(asker(Ask, Log), Q, A) :-
    arg(1, Log, Qs),
    nb_setarg(1, Log, [Q|Qs]),
    call(Ask, Q, A0),
    answer(A0, A).

% The nested frames two frames share (algorithm 38): single frame values,
% and the items of multivalued slots paired by parent and name.
sub_pair(C, O, SC, SO) :-
    frame_own_values(C, S, CVs),
    catch(frame_values(O, S, OVs), _, fail),
    (   slot_multivalued(C, S)
    ->  member(SC, CVs), is_generic(SC),
        member(SO, OVs), is_frame(SO),
        same_kind(SC, SO), same_name(SC, SO)
    ;   CVs = [SC0], OVs = [SO0],
        (   is_generic(SC0), is_frame(SO0)
        ->  SC = SC0, SO = SO0
        ;   is_list(SC0), is_list(SO0)
        ->  nth1(I, SC0, SC), is_generic(SC), nth1(I, SO0, SO), is_frame(SO)
        )
    ),
    same_kind(SC, SO).

is_generic(F) :-
    is_frame(F), frame_kind(F, generic).
