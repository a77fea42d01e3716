% part3 turned a quarter: its 4 in length now runs along Y, so part1 at
% [8,1.5,1] rests on it (it would hang in the air over the unturned block).
loc(part1, [8,1.5,1], [-90,0,1]).   feat(part1, [1,1,1]).
loc(part2, [5,-5,0],  [-90,0,1.5]). feat(part2, [1.5,1.5,1.5]).
loc(part3, [8,0,0],   [-90,90,2]).  feat(part3, [4,2,1]).
arm([5,0,0], [-90,0,0]).
holding(nothing).
attr(part1, colour, red).   attr(part1, shape, cube).  attr(part1, size, small).
attr(part2, colour, green). attr(part2, shape, cube).  attr(part2, size, medium).
attr(part3, colour, blue).  attr(part3, shape, block). attr(part3, size, large).
