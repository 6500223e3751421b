# A cell saved in another encoding: the byte of the "e" with an accent is not UTF-8.
name: latin1
# expect: the file is not UTF-8 text: byte 0xE9 cannot be decoded
robots: [] # café
