# tasks: filled in below
