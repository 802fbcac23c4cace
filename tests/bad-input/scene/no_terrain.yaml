render: {width: 10}
