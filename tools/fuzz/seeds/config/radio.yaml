# radio
device: /dev/ttyUSB0
baud: 115200
protocol: cmdragons2002
reopen_interval_s: 0.5
