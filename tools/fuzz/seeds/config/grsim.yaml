# grsim
address: 127.0.0.1
port: 20011
