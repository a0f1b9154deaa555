int fine = 1;
int broken = ;
