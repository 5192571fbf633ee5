object:
  box: {size: [1, 1, 1]}
 surface_points: 10
