% Numbers a cell cannot hold: each line is refused, with its position.
loc(p1, [1.5NaN,0,0], [-90,0,1]).   feat(p1, [1,1,1]).
loc(p2, [1.0e308,0,0], [-90,0,1]).  feat(p2, [1,1.0Inf,1]).
loc(p3, [6,0,0], [-100,0,1]).       feat(p3, [1,0,1]).
loc(p4, [7,0,-1], [-90,0,5]).       feat(p4, [1,1,0.001]).
arm([20,0,0], [-90,0,3]).
