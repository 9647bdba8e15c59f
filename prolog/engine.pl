:- module(engine, []).
:- reexport([kb, frames, ontology, topo, rdr, world, scenario, episodic, replay, trainer]).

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
  - episodic.pl: events, recall by per-type policies, training;
  - replay.pl: replaying a scenario into the memory;
  - trainer.pl: training a policy with a person (train_manual/4).

```
?- use_module(library(engine)).      % with the engine's prolog/ on the path
?- kb_open_memory([]), frame_describe(event, D).
```
*/
