% Noise-robust generalisation by voting over stored observations (thesis
% 5.2.4, which it leaves to future work): which items of each slot the
% generic frame of an event type keeps.
%
% Input facts:
%   obs(S, O).      observation O (a stored event of the type) counts in
%                   slot S (a slot may be voted on among some of them)
%   has(S, O, I).   item I was observed in slot S in observation O
% Constants (percent and weights):
%   min_share    an item kept must be seen in at least this share of the
%                observations (a false positive seen once is not kept)
%   miss_cost    the cost of an observation none of whose items in a slot
%                is kept
%   keep_cost    the cost of keeping an item
% Output: keep(S, I), the items kept in slot S (as alternatives).  The
% slots are independent: one solve votes on all of them.

#const min_share = 20.
#const miss_cost = 3.
#const keep_cost = 1.

slot(S) :- obs(S, _).
item(S, I) :- has(S, _, I).
total(S, T) :- slot(S), T = #count { O : obs(S, O) }.
support(S, I, N) :- item(S, I), N = #count { O : has(S, O, I) }.

% choose any set of items in each slot ...
{ keep(S, I) } :- item(S, I).

% ... but only items seen often enough
:- keep(S, I), support(S, I, N), total(S, T), N * 100 < T * min_share.

% an observation is explained in a slot when one of its items there is kept
covered(S, O) :- has(S, O, I), keep(S, I).

% explain as many observations as possible with as few items as possible
:~ obs(S, O), not covered(S, O). [miss_cost@1, S, O]
:~ keep(S, I). [keep_cost@1, S, I]

#show keep/2.
