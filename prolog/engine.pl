:- module(engine, []).
:- reexport([kb, frames, ontology, topo, rdr, world, scenario, events, matching, recall,
             induction, explain, episodic, episodes, replay, trainer, training,
             synth]).

/** <module> The episodic-memory engine: the one module to load

Loading this module gives the whole Prolog API of the engine:

  - kb.pl: opening and closing a knowledge base (kb_open/2, kb_close/0);
  - frames.pl: generic and instance frames (frame_define/3, frame_new/3,
    frame_get/3, frame_subclass/3, ...);
  - ontology.pl: ontology files and Allen's interval relations;
  - topo.pl: the rooms of the topological map, their doorways, and the
    grounding of points and objects to rooms (topo_region_at/3);
  - rdr.pl: Ripple-Down Rules with cornerstone cases, shown as clauses;
  - world.pl: the world model and critical states (checkIsCritical);
  - scenario.pl: reading scenario files;
  - events.pl: observations to events (algorithms 15 to 20);
  - matching.pl: frame matching and the default policies (29 to 36);
  - recall.pl: event types and two-phase recall (27);
  - induction.pl: frame intersection, induction, exceptions (40 to 47);
  - explain.pl: why a recall came out as it did;
  - episodic.pl: training from labels, learned rules, forgetting;
  - episodes.pl: asking about the episodes: queries, retrieval by cue,
    navigation, expectations (episodes/2, episodes_retrieve/3,
    episode_expect/2);
  - replay.pl: replaying a scenario into the memory;
  - trainer.pl: training a policy with a person (train_manual/4);
  - training.pl: training a policy on labelled frames, no timeline needed
    (training_start/2, training_train/4, training_ask/3);
  - synth.pl: benchmark event types and the synthesiser of their
    instances (synth_load/2, synth_instances/5).

```
?- use_module(library(engine)).      % with the engine's prolog/ on the path
?- kb_open_memory([]), frame_describe(event, D).
```
*/
