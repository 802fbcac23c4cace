terrain: {source: ../terrain}
