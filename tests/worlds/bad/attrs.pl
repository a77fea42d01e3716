% A second value for one key of one part.
loc(part1, [5,5,0], [-90,0,1]).   feat(part1, [1,1,1]).
attr(part1, colour, red).
attr(part1, shape, cube).
attr(part1, colour, blue).
