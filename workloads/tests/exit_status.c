/*
 * exit_status.c - main returns 3; crt0 passes it to exit(), which writes
 * 0x80000003 to CORESTATUS.  No output.  Expected exit status: 3.
 */
int main(void)
{
    return 3;
}
