%YAML:1.0
---
F: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 0., 0., 0., 0., 0., -1., 0., 1., 0. ]
