fingers: [3
