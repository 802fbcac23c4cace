terrain: {source: gone.png}
