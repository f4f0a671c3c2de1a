anisotropy.type: cubic_harmonic
anisotropy.normal.beta: 1.5
anisotropy.normal.axes: "100"
grains.count: 8
grains.euler_deg: [0, 45, 90]
output.vtk: false
