% Two syntax errors in a row, then a good fact: both errors are reported.
loc(part1, [5,5,0] [-90,0,1]).
feat(part1, [1,1,1)).
feat(part2, [1,1,1]).
