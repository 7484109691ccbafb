%YAML:1.0
---
version: 1
units: m
calibration: metric
cameras:
   -
      name: left
      image_width: 800
      image_height: 800
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1600., 0., 3.9950000000000000e+02, 0., 1600.,
             3.9950000000000000e+02, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: "identity"
      R_unused: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 8.6602540378443871e-01, -4.9999999999999994e-01, 0.,
             -1.7101007166283433e-01, -2.9619813272602386e-01,
             -9.3969262078590843e-01, 4.6984631039295416e-01,
             8.1379768134937380e-01, -3.4202014332566871e-01 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ -1.8301270189221941e-01, 7.0345041258738350e-01,
             2.5291880757916703e+00 ]
   -
      name: right
      image_width: 800
      image_height: 800
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1600., 0., 3.9950000000000000e+02, 0., 1600.,
             3.9950000000000000e+02, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 8.6602540378443871e-01, 4.9999999999999994e-01, 0.,
             1.7101007166283433e-01, -2.9619813272602386e-01,
             -9.3969262078590843e-01, -4.6984631039295416e-01,
             8.1379768134937380e-01, -3.4202014332566871e-01 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ -6.8301270189221930e-01, 5.3244034092454906e-01,
             2.9990343861846247e+00 ]
