# hal: filled in below
