terrain: {source: dem.png}
render: {width: 65536, height: 65536}
