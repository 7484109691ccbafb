%YAML:1.0
---
image_width: 640
image_height: 480
P1: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 800., 0., 320., 0., 0., 800., 240., 0., 0., 0., 1., 0. ]
P2: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 800., 0., 0., -240., 0., 800., 0., 0., 0., 0., 0., 0. ]
