# serial_referee
device: ""
baud: 9600
reopen_interval_s: 1.0
