% Noise-robust generalisation by voting over stored observations (thesis
% 5.2.4, which it leaves to future work): which items of a multivalued slot
% the generic frame of an event type keeps.
%
% Input facts:
%   obs(O).      an observation (a stored event of the type)
%   has(O, I).   item I was observed in the slot in observation O
% Constants (percent and weights):
%   min_share    an item kept must be seen in at least this share of the
%                observations (a false positive seen once is not kept)
%   miss_cost    the cost of an observation none of whose items is kept
%   keep_cost    the cost of keeping an item
% Output: keep(I), the items kept, as alternatives (a multivalued slot).

#const min_share = 20.
#const miss_cost = 3.
#const keep_cost = 1.

item(I) :- has(_, I).
total(T) :- T = #count { O : obs(O) }.
support(I, N) :- item(I), N = #count { O : has(O, I) }.

% choose any set of items ...
{ keep(I) } :- item(I).

% ... but only items seen often enough
:- keep(I), support(I, N), total(T), N * 100 < T * min_share.

% an observation is explained when one of its items is kept
covered(O) :- has(O, I), keep(I).

% explain as many observations as possible with as few items as possible
:~ obs(O), not covered(O). [miss_cost@1, O]
:~ keep(I). [keep_cost@1, I]

#show keep/1.
