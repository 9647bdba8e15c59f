:- module(kb,
          [ kb_open/2,                  % +Directory, +Options
            kb_open_memory/1,           % +Options
            kb_close/0,
            kb_directory/1,             % -Directory
            kb_compact/0
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(journal).
:- use_module(frames).
:- use_module(ontology).
:- use_module(episodic).
:- use_module(policies, [policies_reset/0]).
:- use_module(induction, [induction_reset/0]).
:- use_module(recall, [event_types_reindex/0]).
:- use_module(events, [events_index_reset/0]).
:- use_module(synth, [synth_reset/0]).

/** <module> Opening and closing a knowledge base

A knowledge base is the core ontology, the user's ontology files and the
facts learned since, kept in a directory by the journal (journal.pl).  One
knowledge base is open in a Prolog process at a time.

```
?- kb_open('/tmp/memory', [ontology(['my_frames.pl'])]),
   frame_new(time, T, [weekday=monday, part_of_day=morning]),
   kb_close.
```
*/

%!  kb_open(+Directory, +Options) is det.
%
%   Open the knowledge base kept in Directory (created if missing): load
%   the core ontology and those named in Options, then the facts of the
%   journal; bring the type index of a memory an earlier version wrote up
%   to date (event_types_reindex/0) and make the index of the episodes'
%   types, which is not stored (memory_types_reindex/0; the events'
%   indexes are made when first asked for, events_index_ensure/0).
%   Options:
%
%     - ontology(+Files): further ontology files, loaded in order;
%     - sync(+How), read_only(+Bool): see journal_open/2 (a reader brings
%       the index up to date in memory only).
%
%   Whatever was open before is closed and forgotten first.

kb_open(Dir, Options) :-
    must_be(atom, Dir),
    load_ontologies(Options),
    catch(journal_open(Dir, Options), E, ( frames_reset, throw(E) )),
    derived_reset,          % the journal changed facts behind their backs
    (   journal_read_only   % a reader brings the type index up to date in memory only
    ->  journal_suspended(reindex)
    ;   reindex
    ).

reindex :-
    event_types_reindex,
    memory_types_reindex.

%!  kb_open_memory(+Options) is det.
%
%   Open a knowledge base that lives in memory only (the ontology(Files)
%   option as for kb_open/2).

kb_open_memory(Options) :-
    load_ontologies(Options).

load_ontologies(Options) :-
    must_be(list, Options),
    (   memberchk(ontology(Files), Options)
    ->  must_be(list(atom), Files)
    ;   Files = []
    ),
    frames_reset,
    derived_reset,
    ontology_core_file(Core),
    catch(maplist(ontology_load, [Core|Files]), E, ( frames_reset, throw(E) )),
    memory_init.

%!  kb_close is det.
%
%   Close the knowledge base: sync and close its journal and forget its
%   facts.

kb_close :-
    frames_reset,
    derived_reset.

% Forget what is computed from the facts and kept beside them: frame
% ancestors, compiled policies, intersections made, synthesised origins,
% the episodes' indexes.
derived_reset :-
    frames_cache_reset,
    policies_reset,
    induction_reset,
    synth_reset,
    events_index_reset,
    memory_types_index_reset.

%!  kb_directory(-Directory) is semidet.
%
%   The directory of the open knowledge base, if it is kept on disk.

kb_directory(Dir) :-
    journal_directory(Dir).

%!  kb_compact is det.
%
%   Rewrite the directory as a snapshot and an empty journal (see
%   journal_compact/0).

kb_compact :-
    journal_compact.
