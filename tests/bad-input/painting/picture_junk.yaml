picture: junk.png
regions:
  - style: hemp_fiber
    contour: [[10, 10], [110, 10], [110, 80], [10, 80], [10, 10]]
    corners: {lu: [10, 10], ru: [110, 10], rd: [110, 80], ld: [10, 80]}
