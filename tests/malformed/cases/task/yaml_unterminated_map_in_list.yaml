environment: [{box: {size: [1, 1, 1]}
