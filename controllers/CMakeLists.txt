# controllers: filled in below
