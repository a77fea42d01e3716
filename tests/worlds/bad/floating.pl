loc(part1, [5,5,0], [-90,0,1]).
feat(part1, [1,1,1]).
loc(part2, [8,0,2], [-90,0,1]).
feat(part2, [1,1,1]).
