<?xml version="1.0"?>
<opencv_storage>
<version>1</version>
<units>m</units>
<calibration>metric</calibration>
<cameras>
  <_>
    <name>left</name>
    <image_width>800</image_width>
    <image_height>800</image_height>
    <K type_id="opencv-matrix">
      <rows>3</rows>
      <cols>3</cols>
      <dt>d</dt>
      <data>
        1600. 0. 3.9950000000000000e+02 0. 1600. 3.9950000000000000e+02
        0. 0. 1.</data></K>
    <dist type_id="opencv-matrix">
      <rows>1</rows>
      <cols>5</cols>
      <dt>d</dt>
      <data>
        -1.0000000000000001e-01 0. 0. 0. 0.</data></dist>
    <R type_id="opencv-matrix">
      <rows>3</rows>
      <cols>3</cols>
      <dt>d</dt>
      <data>
        8.6602540378443871e-01 -4.9999999999999994e-01 0.
        -1.7101007166283433e-01 -2.9619813272602386e-01
        -9.3969262078590843e-01 4.6984631039295416e-01
        8.1379768134937380e-01 -3.4202014332566871e-01</data></R>
    <t type_id="opencv-matrix">
      <rows>3</rows>
      <cols>1</cols>
      <dt>d</dt>
      <data>
        -1.8301270189221941e-01 7.0345041258738350e-01
        2.5291880757916703e+00</data></t></_>
  <_>
    <name>right</name>
    <image_width>800</image_width>
    <image_height>800</image_height>
    <K type_id="opencv-matrix">
      <rows>3</rows>
      <cols>3</cols>
      <dt>d</dt>
      <data>
        1600. 0. 3.9950000000000000e+02 0. 1600. 3.9950000000000000e+02
        0. 0. 1.</data></K>
    <dist type_id="opencv-matrix">
      <rows>1</rows>
      <cols>5</cols>
      <dt>d</dt>
      <data>
        0. 2.0000000000000000e-02 0. 0. 0.</data></dist>
    <R type_id="opencv-matrix">
      <rows>3</rows>
      <cols>3</cols>
      <dt>d</dt>
      <data>
        8.6602540378443871e-01 4.9999999999999994e-01 0.
        1.7101007166283433e-01 -2.9619813272602386e-01
        -9.3969262078590843e-01 -4.6984631039295416e-01
        8.1379768134937380e-01 -3.4202014332566871e-01</data></R>
    <t type_id="opencv-matrix">
      <rows>3</rows>
      <cols>1</cols>
      <dt>d</dt>
      <data>
        -6.8301270189221930e-01 5.3244034092454906e-01
        2.9990343861846247e+00</data></t></_></cameras>
</opencv_storage>
