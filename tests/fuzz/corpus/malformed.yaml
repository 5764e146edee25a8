ship: [1, 2
