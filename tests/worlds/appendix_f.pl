% The cell at the start of Appendix F: part2 on part3 on part1 at [3,3,0].
loc(part1, [3,3,0], [-90,0,1]).    feat(part1, [1,1,1]).
loc(part2, [3,3,2], [-90,0,1.5]).  feat(part2, [1.5,1.5,1.5]).
loc(part3, [3,3,1], [-90,0,2]).    feat(part3, [4,2,1]).
arm([3,3,5], [-90,0,3]).
holding(nothing).
attr(part1, colour, red).   attr(part1, shape, cube).  attr(part1, size, small).
attr(part2, colour, green). attr(part2, shape, cube).  attr(part2, size, medium).
attr(part3, colour, blue).  attr(part3, shape, block). attr(part3, size, large).
