wetness: [not, a, number]
