%YAML:1.0
---
version: 1
units: m
calibration: weak
cameras:
   -
      name: left
      image_width: 800
      image_height: 800
   -
      name: right
      image_width: 800
      image_height: 800
F: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 0., -6.8446715923758549e-06, -1.2515644555694614e-03,
       -6.8446715923758549e-06, -4.4821871246064413e-22,
       2.2920313376203788e-02, -1.2515644555694612e-03,
       -1.7451420773895478e-02, 1. ]
