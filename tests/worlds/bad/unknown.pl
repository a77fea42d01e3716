loc(part1, [5,5,0], [-90,0,1]).
feat(part1, [1,1,1]).
colour(part1, red).
