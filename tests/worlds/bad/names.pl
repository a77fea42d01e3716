% Names that cannot name a part, and values that are not values.
loc(nothing, [5,5,0], [-90,0,1]).   feat(nothing, [1,1,1]).
loc('', [3,3,0], [-90,0,1]).
holding(none).
attr(part1, colour, f(_)).
attr(part1, '', red).
