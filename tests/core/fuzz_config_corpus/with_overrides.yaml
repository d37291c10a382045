lidar:
  port: 1
--
lidar.min_range=0.5
extrinsic.lidar_in_imu.translation=[0.1,0,0.7]
