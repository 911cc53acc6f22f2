# app: filled in below
