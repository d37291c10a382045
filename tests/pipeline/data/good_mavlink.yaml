lidar:
  model: vlp16_hires
output:
  destination: "239.255.10.1:14550"
  format: mavlink
