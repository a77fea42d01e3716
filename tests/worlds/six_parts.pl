% Six parts on the table, for requests about more than three.
loc(part1, [5,5,0],  [-90,0,1]).    feat(part1, [1,1,1]).
loc(part2, [5,-5,0], [-90,0,1.5]).  feat(part2, [1.5,1.5,1.5]).
loc(part3, [8,0,0],  [-90,0,2]).    feat(part3, [4,2,1]).
loc(part4, [3,3,0],  [-90,0,1]).    feat(part4, [1,1,1]).
loc(part5, [6,3,0],  [-90,0,1]).    feat(part5, [1,1,1]).
loc(part6, [6,-3,0], [-90,0,1]).    feat(part6, [1,1,1]).
arm([5,0,0], [-90,0,0]).
holding(nothing).
attr(part1, colour, red).    attr(part1, shape, cube).  attr(part1, size, small).
attr(part2, colour, green).  attr(part2, shape, cube).  attr(part2, size, medium).
attr(part3, colour, blue).   attr(part3, shape, block). attr(part3, size, large).
attr(part4, colour, yellow). attr(part4, shape, cube).  attr(part4, size, small).
attr(part5, colour, white).  attr(part5, shape, cube).  attr(part5, size, small).
attr(part6, colour, black).  attr(part6, shape, cube).  attr(part6, size, small).
