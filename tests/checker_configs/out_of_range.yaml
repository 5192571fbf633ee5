fingers: 100
