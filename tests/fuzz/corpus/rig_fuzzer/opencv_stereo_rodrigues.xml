<?xml version="1.0"?>
<opencv_storage>
<imageSize>
  800 800</imageSize>
<M1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1600. 0. 3.9950000000000000e+02 0. 1600. 3.9950000000000000e+02 0.
    0. 1.</data></M1>
<D1 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -1.0000000000000001e-01 0. 0. 0. 0.</data></D1>
<M2 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1600. 0. 3.9950000000000000e+02 0. 1600. 3.9950000000000000e+02 0.
    0. 1.</data></M2>
<D2 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    0. 2.0000000000000000e-02 0. 0. 0.</data></D2>
<R type_id="opencv-matrix">
  <rows>3</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    0. 9.8404381136451613e-01 3.5816265655054952e-01</data></R>
<T type_id="opencv-matrix">
  <rows>1</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    -2.4413930440481209e+00 -4.8209070726490433e-01
    1.3245333323392332e+00</data></T>
</opencv_storage>
