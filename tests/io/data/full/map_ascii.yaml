image: "map_ascii.pgm"
resolution: 0.25
origin: [-3.0, 1.0, 0]
negate: 1
