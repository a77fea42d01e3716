% The SHRDLU cell: Winograd's blocks world (1970) adapted to the
% TeachMover's table, for tests/dialogue/shrdlu.txt.  Every part is one
% the gripper can hold (3 in at most across); SHRDLU's box is a shallow
% tray (part8) that parts are put "in" by putting them on it.
%   part1  large red block,    green cube part2 on it   (turn 1)
%   part3  small red cube,     green pyramid part4 on it
%   part5  large green cube,   red pyramid part6 on it
%   part7  large blue block
%   part8  the box (a white tray), blue pyramid part9 in it
loc(part1, [5,4,0],     [-90,0,2]).   feat(part1, [2,2,1.5]).
loc(part2, [5,4,1.5],   [-90,0,1]).   feat(part2, [1,1,1]).
loc(part3, [4,-4,0],    [-90,0,1]).   feat(part3, [1,1,1]).
loc(part4, [4,-4,1],    [-90,0,1]).   feat(part4, [1,1,1]).
loc(part5, [7,-3,0],    [-90,0,2]).   feat(part5, [2,2,2]).
loc(part6, [7,-3,2],    [-90,0,1]).   feat(part6, [1,1,1]).
loc(part7, [6,-0.5,0],  [-90,0,1.5]). feat(part7, [2,1.5,1.5]).
loc(part8, [8,3,0],     [-90,0,3]).   feat(part8, [3,3,0.5]).
loc(part9, [8,3,0.5],   [-90,0,1]).   feat(part9, [1,1,1]).
arm([5,0,5], [-90,0,0]).
holding(nothing).
attr(part1, colour, red).   attr(part1, shape, block).   attr(part1, size, large).
attr(part2, colour, green). attr(part2, shape, cube).    attr(part2, size, small).
attr(part3, colour, red).   attr(part3, shape, cube).    attr(part3, size, small).
attr(part4, colour, green). attr(part4, shape, pyramid). attr(part4, size, small).
attr(part5, colour, green). attr(part5, shape, cube).    attr(part5, size, large).
attr(part6, colour, red).   attr(part6, shape, pyramid). attr(part6, size, small).
attr(part7, colour, blue).  attr(part7, shape, block).   attr(part7, size, large).
attr(part8, colour, white). attr(part8, shape, box).     attr(part8, size, large).
attr(part9, colour, blue).  attr(part9, shape, pyramid). attr(part9, size, small).
