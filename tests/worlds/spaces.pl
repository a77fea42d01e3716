% A name with a space, and attribute values with spaces, kept whole.
loc('My Part', [5,5,0], [-90,0,1]).   feat('My Part', [1,1,1]).
loc(part2, [5,5,1], [-90,0,1]).       feat(part2, [1,1,1]).
attr('My Part', colour, 'dark red').
attr(part2, colour, "light blue").
attr(part2, weight, 2.5).
