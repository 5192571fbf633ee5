seeds: 2
