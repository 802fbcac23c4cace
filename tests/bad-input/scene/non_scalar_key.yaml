terrain: {source: dem.png}
{[1, 2]: 3}: 4
