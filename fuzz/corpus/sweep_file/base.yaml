name: fuzz
