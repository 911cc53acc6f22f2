# scenario: filled in below
